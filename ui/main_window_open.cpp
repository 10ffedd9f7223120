// Opening a dataset in the workbench: the session made from it, every view and control reset
// for it, the first pose's scan points drawn at once, its detection started; the bundled sample.
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QPlainTextEdit>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>

#include "job_runner.h"
#include "lidar_view.h"
#include "main_window.h"
#include "parameters_panel.h"
#include "picture_view.h"
#include "pose_table_model.h"
#include "residual_chart.h"
#include "start_page.h"

namespace ringcal::ui {

bool MainWindow::OpenDataset(const QString& path) {
  if (jobs_->busy()) {
    ReportError(tr("Busy"), tr("Wait for the running job to end, or cancel it, first."));
    return false;
  }
  if (!opening_session_ && !ConfirmDiscard()) return false;  // OpenSession asked already
  std::vector<std::string> warnings;
  auto dataset = ringcal::OpenDataset(path.toStdString(), &warnings);
  for (const std::string& w : warnings) Log(tr("warning: %1").arg(QString::fromStdString(w)));
  if (!dataset) {
    ReportError(tr("Cannot open the dataset"), QString::fromStdString(dataset.message()));
    return false;
  }
  // A dataset starts from the defaults (a session from its own parameters), the camera model
  // the dataset's own: given with an intrinsics file, else estimated.
  if (!opening_session_ && !parameters_->NonDefault().isEmpty())
    Log(tr("parameters back to their defaults for the new dataset (they were changed: %1)")
            .arg(parameters_->NonDefault().join(", ")));
  pipeline::SessionOptions options =
      opening_session_ ? parameters_->options() : pipeline::SessionOptions{};
  TakeSessionRois(&*dataset);
  auto session = pipeline::Session::FromDataset(*dataset, {}, options);
  session_.reset();
  last_solve_ = {};
  calibrated_once_ = false;
  pose_model_->SetDataset(*dataset);
  NamePictureControls(dataset->target.type);
  pose_view_->resizeColumnsToContents();
  results_->clear();
  ShowWarnings({});
  chart_->SetBars({});
  overlay_tab_->SetPicture({});
  // Not the last dataset's picture while this one's poses are detected.
  image_tab_->SetCaption({});
  image_tab_->SetPlaceholder(tr("Detecting the poses of %1…")
                                 .arg(QString::fromStdString(dataset->root.filename().string())));
  lidar_row_ = overlay_row_ = -1;
  Log(tr("opened %1: %2 poses").arg(path).arg(dataset->poses.size()));
  pages_->setCurrentWidget(views_);
  if (!opening_session_) {
    AddRecentPath(path);
    session_path_.clear();  // a new dataset is no saved session's, and has nothing unsaved
    SetDirty(false);
  }
  statusBar()->showMessage(
      tr("%1 — %2 poses")
          .arg(QString::fromStdString(dataset->root.lexically_normal().string()))
          .arg(dataset->poses.size()));
  SetTitle(QString::fromStdString(dataset->root.filename().string()));
  if (!session) {
    ReportError(tr("The dataset cannot be calibrated yet"),
                QString::fromStdString(session.message()));
  } else {
    session_ = std::make_unique<pipeline::Session>(std::move(*session));
    options.camera_model = session_->camera_model();
    pipeline::SessionOptions defaults;
    defaults.camera_model =
        dataset->camera.intrinsics.empty() ? IntrinsicsSource::kJoint : IntrinsicsSource::kGiven;
    parameters_->SetDefaults(defaults);
    parameters_->SetOptions(options);
    undo_->clear();
    edits_.Clear();
    solve_after_detect_ = false;
    thumbnails_.clear();
    // The first pose's scan points at once in the 3D view, while the poses are detected (a
    // 128-layer dataset's detection takes seconds; the view draws its detection when it ends).
    if (views_->currentIndex() == kLidarView && !dataset->poses.empty())
      lidar_view_->SetPoses(session_->dataset(), session_->poses(), session_->intrinsics(), 0,
                            std::nullopt);
    StartDetect();
  }
  UpdateActions();
  if (pose_model_->rowCount() > 0) SelectPose(0);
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

}  // namespace ringcal::ui
