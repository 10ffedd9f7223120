#include "main_window.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QStatusBar>
#include <QTableView>
#include <opencv2/imgproc.hpp>

#include "io/image_io.h"
#include "pose_table_model.h"

namespace ringcal::ui {

namespace {

QImage ToQImage(const cv::Mat& image) {
  cv::Mat rgb;
  if (image.channels() == 1)
    cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
  else
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888)
      .copy();
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("ringcal workbench"));
  resize(1200, 800);

  image_view_ = new QLabel(tr("Open a dataset (File > Open dataset...)"));
  image_view_->setAlignment(Qt::AlignCenter);
  image_view_->setObjectName("imageView");
  auto* scroll = new QScrollArea;
  scroll->setWidget(image_view_);
  scroll->setWidgetResizable(true);
  setCentralWidget(scroll);

  pose_model_ = new PoseTableModel(this);
  pose_view_ = new QTableView;
  pose_view_->setObjectName("poseTable");
  pose_view_->setModel(pose_model_);
  pose_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  pose_view_->setSelectionMode(QAbstractItemView::SingleSelection);
  pose_view_->horizontalHeader()->setStretchLastSection(true);
  pose_view_->verticalHeader()->setDefaultSectionSize(pose_view_->fontMetrics().height() + 8);
  pose_view_->verticalHeader()->hide();
  auto* poses = new QDockWidget(tr("Poses"), this);
  poses->setObjectName("posesDock");
  poses->setWidget(pose_view_);
  addDockWidget(Qt::LeftDockWidgetArea, poses);
  connect(pose_view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { ShowPose(current.row()); });

  log_ = new QPlainTextEdit;
  log_->setObjectName("log");
  log_->setReadOnly(true);
  auto* log_dock = new QDockWidget(tr("Log"), this);
  log_dock->setObjectName("logDock");
  log_dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock);
  resizeDocks({poses}, {340}, Qt::Horizontal);
  resizeDocks({log_dock}, {140}, Qt::Vertical);

  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open dataset..."), this, &MainWindow::OpenDatasetDialog);
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open the &sample data"), this, &MainWindow::OpenSample);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(poses->toggleViewAction());
  view->addAction(log_dock->toggleViewAction());
  statusBar()->showMessage(tr("No dataset open"));
}

bool MainWindow::OpenDataset(const QString& path) {
  std::vector<std::string> warnings;
  auto dataset = ringcal::OpenDataset(path.toStdString(), &warnings);
  for (const std::string& w : warnings) Log(tr("warning: %1").arg(QString::fromStdString(w)));
  if (!dataset) {
    ReportError(tr("Cannot open the dataset"), QString::fromStdString(dataset.message()));
    return false;
  }
  pose_model_->SetDataset(*dataset);
  pose_view_->resizeColumnsToContents();
  Log(tr("opened %1: %2 poses").arg(path).arg(dataset->poses.size()));
  statusBar()->showMessage(tr("%1 — %2 poses").arg(path).arg(dataset->poses.size()));
  if (pose_model_->rowCount() > 0) pose_view_->selectRow(0);
  return true;
}

bool MainWindow::OpenSample() {
  // Next to an installed binary (share/ringcal/sample), else in the source tree it was built from.
  const QString installed = QCoreApplication::applicationDirPath() + "/../share/ringcal/sample";
  for (const QString& dir : {installed, QStringLiteral(RINGCAL_SAMPLE_DIR)})
    if (QFileInfo::exists(dir + "/dataset.yaml")) return OpenDataset(QDir(dir).canonicalPath());
  ReportError(tr("No sample data"), tr("The sample dataset is not installed (looked in %1 and %2).")
                                        .arg(installed, QStringLiteral(RINGCAL_SAMPLE_DIR)));
  return false;
}

void MainWindow::ShowPose(int row) {
  const Dataset& dataset = pose_model_->dataset();
  if (row < 0 || row >= static_cast<int>(dataset.poses.size())) return;
  const PoseEntry& pose = dataset.poses[static_cast<size_t>(row)];
  auto image = ReadImage(dataset.Resolve(pose.image), ImageColor::kColor);
  if (!image) {
    image_view_->setPixmap({});
    image_view_->setText(
        tr("Pose %1: the image cannot be read").arg(QString::fromStdString(pose.id)));
    Log(tr("error: pose '%1': %2")
            .arg(QString::fromStdString(pose.id), QString::fromStdString(image.message())));
    return;
  }
  image_view_->setPixmap(QPixmap::fromImage(ToQImage(*image)));
}

void MainWindow::Log(const QString& line) {
  log_->appendPlainText(line);
}

void MainWindow::ReportError(const QString& title, const QString& message) {
  Log(tr("error: %1").arg(message));
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, without blocking the event loop
  emit errorReported(message);
}

void MainWindow::OpenDatasetDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a dataset folder"));
  if (!dir.isEmpty()) OpenDataset(dir);
}

}  // namespace ringcal::ui
