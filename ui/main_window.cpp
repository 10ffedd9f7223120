#include "main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QGuiApplication>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>

#include "common/log.h"
#include "compact_header.h"
#include "job_runner.h"
#include "lidar_view.h"
#include "parameters_panel.h"
#include "picture_view.h"
#include "pipeline/session_file.h"
#include "pipeline/summary_text.h"
#include "pose_pictures.h"
#include "pose_table_model.h"
#include "residual_chart.h"
#include "start_page.h"

namespace ringcal::ui {

namespace {

const QSize kThumbnail(48, 36);
// Steps of the progress bar: a job's fraction done shown to a thousandth.
constexpr int kProgressSteps = 1000;

// Small pictures of the poses' images for the pose table, run on the worker after detection: the
// poses from out->size() on, so a job cancelled part way leaves the rest to the next job.
void AddThumbnails(const Dataset& dataset, const std::atomic<bool>* cancel,
                   std::vector<QImage>* out) {
  for (size_t i = out->size(); i < dataset.poses.size(); ++i) {
    if (cancel && cancel->load()) break;
    QImage image(QString::fromStdString(dataset.Resolve(dataset.poses[i].image).string()));
    out->push_back(image.isNull()
                       ? QImage()
                       : image.scaled(kThumbnail, Qt::KeepAspectRatio, Qt::SmoothTransformation));
  }
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("ringcal workbench[*]"));  // [*]: Qt shows the unsaved-changes mark
  // Room for the pose table, a 640-pixel image and the results side by side where the screen has
  // it (the layout the user leaves is restored over this).
  const QScreen* screen = QGuiApplication::primaryScreen();
  const QSize room = screen ? screen->availableGeometry().size() : QSize(1280, 820);
  resize(std::min(1600, room.width()), std::min(960, room.height()));
  jobs_ = new JobRunner(this);
  // The engine's log (from the worker threads too) into the Log dock, on the GUI thread.
  log_listener_ = AddLogListener([this](LogLevel level, const std::string& message) {
    const QString text = QString::fromStdString(message).trimmed();
    QMetaObject::invokeMethod(
        this,
        [this, level, text] {
          Log(level == LogLevel::kInfo
                  ? text
                  : (level == LogLevel::kWarning ? tr("warning: %1") : tr("error: %1")).arg(text));
        },
        Qt::QueuedConnection);
  });

  image_tab_ = new PictureView("imageView", tr("Open a dataset (File > Open dataset...)"));
  image_view_ = image_tab_->label();
  overlay_tab_ =
      new PictureView("overlayView", tr("Calibrate (Ctrl+R) to see the lidar over the image"));
  overlay_view_ = overlay_tab_->label();
  BuildPictureControls();
  views_ = new QTabWidget;
  views_->addTab(image_tab_, tr("Image"));
  views_->addTab(overlay_tab_, tr("Overlay"));
  lidar_view_ = new LidarView;
  lidar_view_->setObjectName("lidarView");
  views_->addTab(lidar_view_, tr("3D lidar"));
  BuildLidarRegionControls();
  start_page_ = new StartPage;
  connect(start_page_, &StartPage::openPath, this, &MainWindow::OpenPath);
  connect(start_page_, &StartPage::browseDataset, this, &MainWindow::OpenDatasetDialog);
  connect(start_page_, &StartPage::browseSession, this, &MainWindow::OpenSessionDialog);
  connect(start_page_, &StartPage::openSample, this, &MainWindow::OpenSample);
  pages_ = new QStackedWidget;
  pages_->addWidget(start_page_);
  pages_->addWidget(views_);
  setCentralWidget(pages_);
  // A stack is as wide as its widest page; the page not shown gives up its minimum size, so the
  // start page's text does not keep the picture tabs (and the docks beside them) wide.
  connect(pages_, &QStackedWidget::currentChanged, this, [this](int current) {
    for (int i = 0; i < pages_->count(); ++i)
      pages_->widget(i)->setSizePolicy(
          i == current ? QSizePolicy::Preferred : QSizePolicy::Ignored,
          i == current ? QSizePolicy::Preferred : QSizePolicy::Ignored);
  });
  views_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
  setAcceptDrops(true);
  connect(views_, &QTabWidget::currentChanged, this, [this](int index) {
    if (index == kOverlayView && overlay_row_ != CurrentPose()) ShowOverlay(CurrentPose());
    if (index == kLidarView && lidar_row_ != CurrentPose()) ShowLidar(CurrentPose());
  });

  pose_model_ = new PoseTableModel(this);
  // Sorted through a proxy (click a header: by residual, to find the worst poses); the rest of
  // the window speaks in the model's (the dataset's) rows.
  pose_sort_ = new QSortFilterProxyModel(this);
  pose_sort_->setSourceModel(pose_model_);
  pose_sort_->setSortRole(PoseTableModel::kSortRole);
  pose_view_ = new QTableView;
  pose_view_->setObjectName("poseTable");
  pose_view_->setHorizontalHeader(new CompactHeader(pose_view_));
  pose_view_->setModel(pose_sort_);
  pose_view_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  pose_view_->setSortingEnabled(true);
  // The sorted column takes the room for its arrow.
  connect(pose_view_->horizontalHeader(), &QHeaderView::sortIndicatorChanged, this,
          [this] { FitPosesDock(); });
  pose_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  pose_view_->setSelectionMode(QAbstractItemView::SingleSelection);
  pose_view_->horizontalHeader()->setStretchLastSection(true);
  pose_view_->verticalHeader()->hide();
  pose_view_->verticalHeader()->setDefaultSectionSize(
      std::max(kThumbnail.height() + 4, pose_view_->fontMetrics().height() + 8));
  pose_view_->setIconSize(kThumbnail);
  auto* poses = poses_dock_ = new QDockWidget(tr("Poses"), this);
  poses->setObjectName("posesDock");
  poses->setWidget(pose_view_);
  addDockWidget(Qt::LeftDockWidgetArea, poses);
  connect(pose_view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { ShowPose(pose_sort_->mapToSource(current).row()); });
  connect(pose_model_, &PoseTableModel::useToggled, this, &MainWindow::OnUseToggled);

  parameters_ = new ParametersPanel;
  connect(parameters_, &ParametersPanel::edited, this, &MainWindow::OnParametersEdited);
  auto* parameters_dock = new QDockWidget(tr("Parameters"), this);
  parameters_dock->setObjectName("parametersDock");
  auto* parameters_scroll = new QScrollArea;
  parameters_scroll->setWidget(parameters_);
  parameters_scroll->setWidgetResizable(true);
  parameters_dock->setWidget(parameters_scroll);
  undo_ = new QUndoStack(this);
  auto* results_dock = results_dock_ = new QDockWidget(tr("Results"), this);
  results_dock->setObjectName("resultsDock");
  results_dock->setWidget(BuildResultsPane());
  parameters_dock_ = parameters_dock;
  addDockWidget(Qt::RightDockWidgetArea, results_dock);
  addDockWidget(Qt::RightDockWidgetArea, parameters_dock);
  tabifyDockWidget(results_dock, parameters_dock);
  results_dock->raise();

  log_ = new QPlainTextEdit;
  log_->setObjectName("log");
  log_->setReadOnly(true);
  auto* log_dock = log_dock_ = new QDockWidget(tr("Log"), this);
  log_dock->setObjectName("logDock");
  log_dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock);
  resizeDocks({poses, results_dock}, {360, 470}, Qt::Horizontal);
  resizeDocks({log_dock}, {kLogDockHeightPx}, Qt::Vertical);

  BuildMenus({poses, results_dock, parameters_dock, log_dock});

  progress_ = new QProgressBar;
  progress_->setObjectName("progressBar");
  progress_->setRange(0, kProgressSteps);
  progress_->setMaximumWidth(260);
  progress_->hide();
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancelButton");
  cancel_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, this, &MainWindow::CancelJob);
  connect(jobs_, &JobRunner::progress, this, &MainWindow::ShowStage);
  statusBar()->showMessage(tr("No dataset open"));
  UpdateActions();
  // The window's layout of the last run.
  QSettings settings("ringcal", "workbench");
  restoreGeometry(settings.value("geometry").toByteArray());
  restoreState(settings.value("state").toByteArray());
  // Which arrangement that is (a narrow window's leaves the results under the picture).
  narrow_layout_ = dockWidgetArea(results_dock_) == Qt::BottomDockWidgetArea;
  results_split_->setOrientation(narrow_layout_ ? Qt::Horizontal : Qt::Vertical);
}

MainWindow::~MainWindow() {
  jobs_->Cancel();
  jobs_->Wait();
  RemoveLogListener(log_listener_);
}

bool MainWindow::Calibrate() {
  if (!session_ || jobs_->busy()) return false;
  pipeline::Session* s = session_.get();
  pipeline::Session::SolveOutcome* out = &last_solve_;
  std::vector<QImage>* thumbs = &thumbnails_;
  const bool started = jobs_->Start(
      [s, out, thumbs](const std::atomic<bool>* cancel, const ProgressFn& p) {
        *out = s->Solve(cancel, p);  // detecting the poses a cancelled detection left
        AddThumbnails(s->dataset(), cancel, thumbs);
      },
      [this](bool cancelled) { OnJobEnded(&MainWindow::OnCalibrateEnded, cancelled); });
  UpdateActions();
  return started;
}

void MainWindow::StartDetect() {
  pipeline::Session* s = session_.get();
  std::vector<QImage>* thumbs = &thumbnails_;
  jobs_->Start(
      [s, thumbs](const std::atomic<bool>* cancel, const ProgressFn& p) {
        s->Detect(cancel, p);
        AddThumbnails(s->dataset(), cancel, thumbs);
      },
      [this](bool cancelled) { OnJobEnded(&MainWindow::OnDetectEnded, cancelled); });
  UpdateActions();
}

void MainWindow::CancelJob() {
  jobs_->Cancel();
  Log(tr("cancelling..."));
}

void MainWindow::OnJobEnded(bool (MainWindow::*ended)(bool cancelled), bool cancelled) {
  if (close_when_job_ends_) {
    close_when_job_ends_ = false;
    edits_ = SessionEdits();  // the edits go with the dataset (saved or discarded when asked)
    SetDirty(false);
    CloseDataset();
    return;
  }
  UpdateActions();
  if (!session_) return;
  pose_model_->SetDetections(session_->poses());
  if (thumbnails_.size() != pose_model_->thumbnail_count()) pose_model_->SetThumbnails(thumbnails_);
  if (!(this->*ended)(cancelled)) return;
  ShowPose(CurrentPose());
  // A cancelled job's queued edits are applied without starting another job: the user stopped.
  if (!edits_.empty())
    Log(tr("%n edit(s) made during the job applied", "", static_cast<int>(edits_.size())));
  ApplyEdits(!cancelled);
}

bool MainWindow::OnDetectEnded(bool cancelled) {
  FitPosesDock();
  int usable = 0;
  for (const auto& p : session_->poses()) usable += p.Usable();
  Log(cancelled
          ? tr("detection cancelled")
          : tr("detections: %1 of %2 poses usable").arg(usable).arg(session_->poses().size()));
  // Each pose's verdict and the intrinsics estimate came through the engine's log.
  if (!cancelled && session_->IntrinsicsEstimated() && session_->intrinsics_estimate() &&
      !session_->intrinsics_estimate()->usable)
    ReportError(tr("The camera intrinsics could not be estimated"),
                QString::fromStdString(session_->intrinsics_estimate()->verdict));
  emit detectionFinished();
  if (solve_after_detect_ && !cancelled) {
    solve_after_detect_ = false;
    ShowPose(CurrentPose());
    Calibrate();
    return false;
  }
  return true;
}

bool MainWindow::OnCalibrateEnded(bool) {
  calibrated_once_ = true;
  const auto& summary = last_solve_.summary;
  ShowResult();
  if (last_solve_.result) {
    Log(tr("calibrated: residual %1 mm").arg(1000 * last_solve_.result->residual_rms, 0, 'f', 2));
    SetDirty(true);
  } else {
    const QString why = QString::fromStdString(summary.message);
    if (summary.outcome == extrinsic::CalibrateSummary::Outcome::kCancelled)
      Log(tr("calibration cancelled"));
    else if (summary.Refused())
      ReportError(tr("Calibration refused"), why);
    else
      ReportError(tr("Calibration not possible"), why);
  }
  emit calibrationFinished(last_solve_.result.has_value());
  return true;
}

void MainWindow::ApplyEdits(bool start_job) {
  if (edits_.empty() || !session_ || jobs_->busy()) return;
  const EditEffect effect = edits_.ApplyAll(session_.get());
  if (!start_job) {
    if (effect == EditEffect::kDetect)
      Log(tr("the poses they change are detected again with the next Calibrate"));
    else if (effect == EditEffect::kSolve && calibrated_once_)
      Log(tr("they take effect with the next Calibrate"));
    return;
  }
  if (effect == EditEffect::kDetect) {
    solve_after_detect_ = solve_after_detect_ || calibrated_once_;
    StartDetect();
  } else if (effect == EditEffect::kSolve && calibrated_once_) {
    Calibrate();  // from the cached detections
  }
}

void MainWindow::UpdateActions() {
  const bool busy = jobs_->busy();
  calibrate_action_->setEnabled(session_ && !busy);
  // The last result is the worker's while a calibration runs.
  export_action_->setEnabled(last_solve_.result.has_value() && !busy);
  report_action_->setEnabled(last_solve_.result.has_value() && !busy);
  Guide();
  const bool starting = busy && progress_->isHidden();  // a job began since the last call
  progress_->setVisible(busy);
  cancel_->setVisible(busy);
  if (starting) ShowStage(tr("starting"), 0);  // not the bar's bare "0"
}

void MainWindow::SetTitle(const QString& name) {
  setWindowTitle(name.isEmpty() ? tr("ringcal workbench[*]")
                                : tr("%1[*] — ringcal workbench").arg(name));
}

void MainWindow::ShowStage(const QString& stage, double fraction) {
  progress_->setValue(static_cast<int>(kProgressSteps * fraction));
  // One line, cut with an ellipsis to the bar (a long stage wrapped onto two clipped lines); the
  // whole of it in the tooltip. '%' is the bar's placeholder character.
  const int room = progress_->contentsRect().width() - 8;
  const QString shown = progress_->fontMetrics().elidedText(stage, Qt::ElideRight, room);
  progress_->setFormat(QString(shown).replace('%', "%%"));
  progress_->setToolTip(stage);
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

}  // namespace ringcal::ui
