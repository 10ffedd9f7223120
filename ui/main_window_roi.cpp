// The camera's region of interest, per pose: drawn on the Image tab, undoable, kept in the
// session file; the pose is detected again inside it (and re-solved once the user has
// calibrated).
#include <QToolButton>
#include <QUndoStack>

#include "job_runner.h"
#include "main_window.h"
#include "picture_view.h"
#include "value_command.h"

namespace ringcal::ui {

namespace {

QString Describe(const std::optional<ImageRoi>& roi) {
  if (!roi) return QObject::tr("the whole image");
  return QObject::tr("%1 x %2 pixels at (%3, %4)")
      .arg(roi->width)
      .arg(roi->height)
      .arg(roi->x)
      .arg(roi->y);
}

}  // namespace

void MainWindow::BuildRegionControls() {
  roi_button_ = new QToolButton;
  roi_button_->setObjectName("roiButton");
  roi_button_->setText(tr("Draw region"));
  roi_button_->setToolTip(
      tr("Drag a rectangle around the target: the camera looks for the ring only inside it "
         "(for a scene with two rings, or clutter that looks like one)"));
  roi_button_->setCheckable(true);
  auto* clear = new QToolButton;
  clear->setObjectName("clearRoiButton");
  clear->setText(tr("Whole image"));
  clear->setToolTip(tr("Forget the pose's region: look for the ring in the whole image"));
  connect(roi_button_, &QToolButton::toggled, image_tab_, &PictureView::SetRegionMode);
  connect(image_tab_, &PictureView::regionModeChanged, roi_button_, &QToolButton::setChecked);
  connect(image_tab_, &PictureView::regionDrawn, this, [this](const QRect& r) {
    const int row = CurrentPose();
    if (session_ && row >= 0) SetImageRoi(row, ImageRoi{r.x(), r.y(), r.width(), r.height()});
  });
  connect(clear, &QToolButton::clicked, this, [this] {
    if (session_ && CurrentPose() >= 0) SetImageRoi(CurrentPose(), std::nullopt);
  });
  image_tab_->AddControl(roi_button_);
  image_tab_->AddControl(clear);
}

void MainWindow::SetImageRoi(int row, const std::optional<ImageRoi>& roi) {
  if (!session_ || row < 0 || row >= static_cast<int>(session_->dataset().poses.size())) return;
  const PoseEntry& entry = session_->dataset().poses[static_cast<size_t>(row)];
  // A region queued while a job runs is the one to undo back from.
  std::optional<ImageRoi> before = entry.image_roi;
  for (const auto& [id, r] : pending_rois_)
    if (id == entry.id) before = r;
  if (before == roi) return;
  const QString id = QString::fromStdString(entry.id);
  undo_->push(new ValueCommand<std::optional<ImageRoi>>(
      roi ? tr("set the region of pose %1").arg(id) : tr("clear the region of pose %1").arg(id),
      before, roi, [this, id](const std::optional<ImageRoi>& r) { ApplyImageRoi(id, r); }));
}

void MainWindow::ApplyImageRoi(const QString& id, const std::optional<ImageRoi>& roi) {
  if (!session_) return;
  pending_rois_.emplace_back(id.toStdString(), roi);
  SetDirty(true);
  Log(tr("pose '%1': the camera looks in %2").arg(id, Describe(roi)));
  if (!jobs_->busy()) ApplyPendingRois();  // else when the running job ends
}

void MainWindow::ApplyPendingRois() {
  if (pending_rois_.empty() || !session_ || jobs_->busy()) return;
  for (const auto& [id, roi] : pending_rois_) session_->SetImageRoi(id, roi);
  pending_rois_.clear();
  solve_after_detect_ = solve_after_detect_ || calibrated_once_;
  pipeline::Session* s = session_.get();
  jobs_->Start("detect", [s](const std::atomic<bool>* cancel, const pipeline::ProgressFn& p) {
    s->Detect(cancel, p);
  });
  UpdateActions();
}

void MainWindow::TakeSessionRois(Dataset* dataset) {
  for (PoseEntry& p : dataset->poses) {
    const auto roi = session_rois_.find(p.id);
    if (roi != session_rois_.end()) p.image_roi = roi->second;
  }
  for (const auto& [id, roi] : session_rois_)
    if (!dataset->FindPose(id))
      Log(tr("warning: the session's region of pose '%1' is left out: the dataset has no such "
             "pose")
              .arg(QString::fromStdString(id)));
  session_rois_.clear();
}

}  // namespace ringcal::ui
