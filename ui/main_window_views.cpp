// The workbench's views of the selected pose (image, overlay, 3D), the results panel, and how
// a pose gets selected or a file opened (dialogs, a drop on the window).
#include <QCheckBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHeaderView>
#include <QLabel>
#include <QMimeData>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QResizeEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>
#include <iterator>

#include "job_runner.h"
#include "lidar_view.h"
#include "main_window.h"
#include "picture_view.h"
#include "pipeline/overlay.h"
#include "pipeline/summary_text.h"
#include "pose_pictures.h"
#include "pose_table_model.h"
#include "residual_chart.h"
#include "start_page.h"

namespace ringcal::ui {

namespace {
// Characters of a pose's reason in the summary's verdict column, beside the chart on a narrow
// window and in the dock of a wide one ("rejected by the operator" whole): the table then fits;
// the pose table's Status tooltip and the log have the whole reason.
constexpr size_t kVerdictCharsNarrow = 14, kVerdictCharsWide = 24;
// Narrower than this, pixels, the pose table (about 330 px with its thumbnails), a picture worth
// looking at (600) and the summary (about 430) do not stand side by side.
constexpr int kNarrowWindowPx = 1360;
// Percent of the window's width a dock fitted to its contents may take: the pose table whole
// (its six columns, 375 px with the thumbnails and ids like pose10) beside a picture of
// 600 px on a 1024 px screen; the summary in a wide window.
constexpr int kPosesDockMaxShare = 38, kResultsDockMaxShare = 36;
// Percent of the window's height the results take under the picture on a narrow window: the
// picture keeps more than half.
constexpr int kNarrowResultsShare = 42;
// Percent of the results' width the summary may take beside the chart on a narrow window: the
// chart keeps at least a quarter.
constexpr int kNarrowSummaryMaxShare = 75;
}  // namespace

void MainWindow::ShowView(View view) {
  views_->setCurrentIndex(view);
}

void MainWindow::ShowPose(int row) {
  ShowImage(row);
  ShowOverlay(row);
  ShowLidar(row);
}

bool MainWindow::CanShowPose(int row) const {
  // While a job runs the session is the worker's; the views update when it ends.
  return session_ && !jobs_->busy() && row >= 0 && row < pose_model_->rowCount();
}

void MainWindow::ShowImage(int row) {
  if (!CanShowPose(row)) return;
  const Dataset& d = session_->dataset();
  const PoseEntry& entry = d.poses[static_cast<size_t>(row)];
  std::optional<Rigid3> T;
  if (last_solve_.result) T = last_solve_.result->T_camera_lidar;
  const QImage picture = DetectionPicture(d, entry, session_->poses()[static_cast<size_t>(row)],
                                          session_->intrinsics(), T, layers_);
  if (picture.isNull())
    image_tab_->SetPlaceholder(
        tr("Pose %1: the image cannot be read").arg(QString::fromStdString(entry.id)));
  else
    image_tab_->SetPicture(picture);
  // The pose and how it fits, on the picture itself.
  QString caption = QString::fromStdString(entry.id);
  const PoseRow& r = pose_model_->rows()[static_cast<size_t>(row)];
  if (r.outcome && r.outcome->residual_rms > 0)
    caption += tr(" · residual %1 mm").arg(1000 * r.outcome->residual_rms, 0, 'f', 2);
  else if (r.rejected && r.last_residual > 0)
    caption += tr(" · rejected (residual %1 mm when used)").arg(1000 * r.last_residual, 0, 'f', 2);
  if (PoseTableModel::LeftOutBySolver(r)) caption += tr(" · left out");
  image_tab_->SetCaption(picture.isNull() ? QString() : caption);
}

void MainWindow::ShowOverlay(int row) {
  if (!CanShowPose(row)) return;
  overlay_row_ = -1;
  if (!last_solve_.result || views_->currentIndex() != kOverlayView) return;
  const Dataset& d = session_->dataset();
  overlay_tab_->SetPicture(OverlayPicture(
      d, d.poses[static_cast<size_t>(row)], session_->poses()[static_cast<size_t>(row)],
      session_->intrinsics(), last_solve_.result->T_camera_lidar, overlay_options_));
  overlay_row_ = row;
}

void MainWindow::ShowLidar(int row) {
  if (!CanShowPose(row)) return;
  lidar_row_ = -1;
  if (views_->currentIndex() != kLidarView) return;
  std::optional<Rigid3> T;
  if (last_solve_.result) T = last_solve_.result->T_camera_lidar;
  lidar_view_->SetPoses(session_->dataset(), session_->poses(), session_->intrinsics(), row, T);
  lidar_row_ = row;
}

void MainWindow::OpenDatasetDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a dataset folder"));
  if (!dir.isEmpty()) OpenDataset(dir);
}

void MainWindow::ShowResult() {
  const auto& result = last_solve_.result;
  // Refused: red, and no transform, whatever the last one was; the table says which poses
  // disagree.
  const bool refused = !result && last_solve_.summary.Refused();
  pose_model_->SetResult(result, last_solve_.summary.poses, refused);
  results_->setStyleSheet(refused ? QStringLiteral("QPlainTextEdit { color: #b41e1e; }")
                                  : QString());
  if (!result) {
    // A sentence, not a table: wrapped to the dock's width.
    results_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    results_->setPlainText(
        (refused ? tr("Calibration refused: %1") : tr("Calibration not possible: %1"))
            .arg(QString::fromStdString(last_solve_.summary.message)));
    ShowWarnings({});
    chart_->SetBars({});
    return;
  }
  // The table unwrapped, its columns aligned; the warnings, long sentences, wrapped below it.
  const QString table = QString::fromStdString(
      pipeline::FormatSummary(last_solve_.summary, *result, /*warnings=*/false,
                              narrow_layout_ ? kVerdictCharsNarrow : kVerdictCharsWide));
  results_->setLineWrapMode(QPlainTextEdit::NoWrap);
  results_->setPlainText(table.trimmed());
  QStringList warnings;
  for (const std::string& w : last_solve_.summary.warnings) warnings << QString::fromStdString(w);
  ShowWarnings(warnings);
  FitResultsDock(table);
  std::vector<ResidualBar> bars;
  for (const PoseOutcome& o : result->poses) {
    ResidualBar b{QString::fromStdString(o.id), 1000 * o.residual_rms, 0, o.used};
    for (const extrinsic::PoseVerdict& v : last_solve_.summary.poses)
      if (v.id == o.id) b.loo_mm = 1000 * v.loo_translation;
    if (o.residual_rms > 0 || o.used) bars.push_back(b);
  }
  chart_->SetBars(bars);
}

void MainWindow::FitDock(QDockWidget* dock, QAbstractScrollArea* area, int content,
                         int max_percent) {
  // What the dock needs around its widget's viewport, and a vertical scroll bar that may come.
  int chrome = dock->width() - area->viewport()->width();
  if (!area->verticalScrollBar()->isVisible())
    chrome += area->verticalScrollBar()->sizeHint().width();
  const int wanted = std::min(content + chrome, width() * max_percent / 100);
  if (dock->width() < wanted) resizeDocks({dock}, {wanted}, Qt::Horizontal);
}

QWidget* MainWindow::BuildResultsPane() {
  results_ = new QPlainTextEdit;
  results_->setObjectName("results");
  results_->setReadOnly(true);
  results_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  results_->setPlaceholderText(tr("No calibration yet"));
  results_->setLineWrapMode(QPlainTextEdit::NoWrap);
  result_warnings_ = new QLabel;
  result_warnings_->setObjectName("resultWarnings");
  result_warnings_->setWordWrap(true);
  result_warnings_->setTextFormat(Qt::PlainText);
  result_warnings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  result_warnings_->setStyleSheet(
      "QLabel { background: #fff3d1; color: #5a3d00; border: 1px solid #e3b341; padding: 4px; }");
  result_warnings_->hide();
  auto* summary = new QWidget;
  auto* column = new QVBoxLayout(summary);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  guidance_ = new QLabel;
  guidance_->setObjectName("guidance");
  guidance_->setWordWrap(true);
  guidance_->setStyleSheet("QLabel { background: #e8f0fb; padding: 3px; }");
  column->addWidget(guidance_);
  column->addWidget(results_, 1);
  column->addWidget(result_warnings_);
  chart_ = new ResidualChart;
  // The chart is as tall as its poses' bars; scrolled, so that twenty or fifty poses never push
  // the picture out of a small window.
  auto* chart_area = new QScrollArea;
  chart_area->setObjectName("residualChartArea");
  chart_area->setWidget(chart_);
  chart_area->setWidgetResizable(true);
  chart_area->setFrameShape(QFrame::NoFrame);
  chart_area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* split = results_split_ = new QSplitter(Qt::Vertical);
  split->addWidget(summary);
  split->addWidget(chart_area);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->installEventFilter(this);
  return split;
}

void MainWindow::ShowWarnings(const QStringList& warnings) {
  QStringList lines;
  for (const QString& w : warnings) lines << tr("Warning: %1").arg(w);
  result_warnings_->setText(lines.join('\n'));
  result_warnings_->setVisible(!warnings.isEmpty());
}

void MainWindow::FitResultsDock(const QString& text) {
  int widest = 0;
  for (const QString& line : text.split('\n'))
    widest = std::max(widest, results_->fontMetrics().horizontalAdvance(line));
  const int content = widest + 2 * static_cast<int>(results_->document()->documentMargin()) + 2;
  if (narrow_layout_) {
    // Beside the chart: the summary its width (and a scroll bar's), the chart the rest.
    const int summary = content + results_->verticalScrollBar()->sizeHint().width() + 4;
    const int total = results_split_->width();
    const int shown = std::min(summary, total * kNarrowSummaryMaxShare / 100);
    results_split_->setSizes({shown, total - shown});
    return;
  }
  FitDock(results_dock_, results_, content, kResultsDockMaxShare);
}

bool MainWindow::ArrangeDocks() {
  const bool narrow = width() < kNarrowWindowPx;
  if (narrow == narrow_layout_) return false;
  narrow_layout_ = narrow;
  // Narrow: the pose list down the whole left side, the results (summary beside chart), the
  // parameters and the log in tabs under the picture.
  setCorner(Qt::BottomLeftCorner, narrow ? Qt::LeftDockWidgetArea : Qt::BottomDockWidgetArea);
  const Qt::DockWidgetArea area = narrow ? Qt::BottomDockWidgetArea : Qt::RightDockWidgetArea;
  addDockWidget(area, results_dock_);
  addDockWidget(area, parameters_dock_);
  tabifyDockWidget(results_dock_, parameters_dock_);
  if (narrow) {
    tabifyDockWidget(results_dock_, log_dock_);
  } else {
    addDockWidget(Qt::BottomDockWidgetArea, log_dock_);
    resizeDocks({log_dock_}, {kLogDockHeightPx}, Qt::Vertical);
  }
  results_split_->setOrientation(narrow ? Qt::Horizontal : Qt::Vertical);
  if (narrow) resizeDocks({results_dock_}, {height() * kNarrowResultsShare / 100}, Qt::Vertical);
  results_dock_->raise();
  return true;
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // Beside the chart, the summary keeps its width as the results pane resizes.
  if (watched == results_split_ && event->type() == QEvent::Resize && narrow_layout_ &&
      !jobs_->busy() && last_solve_.result)
    FitResultsDock(results_->toPlainText());
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  const bool arranged = ArrangeDocks();
  if (arranged || event->size().width() > event->oldSize().width()) {
    // After the docks have their new place (the layout settles on the next pass).
    QTimer::singleShot(0, this, [this, arranged] {
      FitPosesDock();
      if (jobs_->busy() || !last_solve_.result) return;  // the result is the worker's meanwhile
      if (arranged)
        ShowResult();  // its verdicts cut for the new place; fits the dock too
      else
        FitResultsDock(results_->toPlainText());
    });
  }
}

void MainWindow::FitPosesDock() {
  // The columns at their contents' width, measured without the last one's stretch.
  QHeaderView* header = pose_view_->horizontalHeader();
  header->setStretchLastSection(false);
  pose_view_->resizeColumnsToContents();
  const int columns = header->length();
  header->setStretchLastSection(true);
  FitDock(poses_dock_, pose_view_, columns, kPosesDockMaxShare);
}

void MainWindow::NamePictureControls(TargetType type) {
  // In DetectionLayers' order: what pose_pictures.cpp draws for each.
  const bool ring = type == TargetType::kRing;
  // Short names (the row fits a 600-pixel picture), the whole of what they draw as tooltips.
  const QString names[] = {ring ? tr("Ellipses") : tr("Outline"),
                           ring ? tr("Edges") : tr("Corners"), tr("Centre"), tr("Lidar")};
  const QString tips[] = {
      ring ? tr("The ring's two ellipses") : tr("The board's outline"),
      ring ? tr("The sub-pixel edge points of both the ring's edges") : tr("The corners found"),
      ring ? tr("The ring's centre") : tr("The board's centre"),
      ring ? tr("The lidar's circle, taken into the image by the transform")
           : tr("The lidar's board rectangle, taken into the image by the transform")};
  for (size_t i = 0; i < layer_boxes_.size() && i < std::size(names); ++i) {
    layer_boxes_[i]->setText(names[i]);
    layer_boxes_[i]->setToolTip(tips[i]);
  }
}

void MainWindow::BuildPictureControls() {
  // Image: the region of interest first (on a narrow tab the last controls fold into a menu),
  // then which detections to draw.
  BuildRegionControls();
  struct Toggle {
    const char* label;
    bool DetectionLayers::*layer;
  };
  const Toggle toggles[] = {{"Ellipses", &DetectionLayers::ellipses},
                            {"Edge points", &DetectionLayers::edges},
                            {"Centre", &DetectionLayers::centre},
                            {"Lidar circle", &DetectionLayers::lidar_circle}};
  for (const Toggle& t : toggles) {
    auto* box = new QCheckBox(tr(t.label));
    layer_boxes_.push_back(box);
    box->setChecked(true);
    connect(box, &QCheckBox::toggled, this, [this, layer = t.layer](bool on) {
      layers_.*layer = on;
      ShowImage(CurrentPose());
    });
    image_tab_->AddControl(box);
  }
  // Overlay: how the lidar impacts are drawn.
  auto* opacity = new QSlider(Qt::Horizontal);
  opacity->setObjectName("overlayOpacity");
  opacity->setRange(static_cast<int>(100 * pipeline::kMinOverlayOpacity), 100);  // percent
  opacity->setValue(static_cast<int>(100 * overlay_options_.opacity));
  opacity->setMaximumWidth(140);
  auto* size = new QSpinBox;
  size->setObjectName("overlayPointSize");
  size->setRange(1, pipeline::kMaxOverlayPointRadiusPx);
  size->setValue(overlay_options_.point_radius);
  size->setSuffix(tr(" px"));
  connect(opacity, &QSlider::valueChanged, this, [this](int v) {
    overlay_options_.opacity = v / 100.0;
    ShowOverlay(CurrentPose());
  });
  connect(size, qOverload<int>(&QSpinBox::valueChanged), this, [this](int v) {
    overlay_options_.point_radius = v;
    ShowOverlay(CurrentPose());
  });
  overlay_tab_->AddControl(new QLabel(tr("Opacity") + " "));
  overlay_tab_->AddControl(opacity);
  overlay_tab_->AddControl(new QLabel(" " + tr("Point size") + " "));
  overlay_tab_->AddControl(size);
}

int MainWindow::CurrentPose() const {
  return pose_sort_->mapToSource(pose_view_->currentIndex()).row();
}

void MainWindow::SelectPose(int row) {
  pose_view_->selectRow(pose_sort_->mapFromSource(pose_model_->index(row, 0)).row());
}

void MainWindow::OpenSessionDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a session"), QString(),
                                                    tr("ringcal sessions (*.ringcal)"));
  if (!path.isEmpty()) OpenSession(path);
}

bool MainWindow::OpenPath(const QString& path) {
  return path.endsWith(".ringcal") ? OpenSession(path) : OpenDataset(path);
}

bool MainWindow::showing_start_page() const {
  return pages_->currentWidget() == start_page_;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return;
  event->acceptProposedAction();
  OpenPath(urls.front().toLocalFile());
}

}  // namespace ringcal::ui
