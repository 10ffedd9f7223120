// A pose's regions of interest: the camera's drawn on the Image tab, the lidar's box set by
// picking the target in the 3D view. Undoable and kept in the session file; the pose is detected
// again inside them (and re-solved once the user has calibrated).
#include <QToolButton>
#include <QUndoStack>

#include "job_runner.h"
#include "lidar_view.h"
#include "main_window.h"
#include "picture_view.h"
#include "pipeline/pose_regions.h"
#include "pipeline/session_file.h"
#include "value_command.h"

namespace ringcal::ui {

namespace {

// The queue's edit of one of a pose's regions (`field`, set through `set`): nothing to do again
// when the pose has that region already, else its detection.
template <typename Region>
SessionEdits::Apply RegionEdit(const std::string& pose, const std::optional<Region>& region,
                               std::optional<Region> PoseEntry::*field,
                               bool (pipeline::Session::*set)(const std::string&,
                                                              const std::optional<Region>&)) {
  return [pose, region, field, set](pipeline::Session* s) {
    const PoseEntry* p = s->dataset().FindPose(pose);
    if (!p || p->*field == region) return EditEffect::kNone;
    (s->*set)(pose, region);
    return EditEffect::kDetect;
  };
}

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
  const auto* queued = edits_.Queued<std::optional<ImageRoi>>(ImageRoiKey(entry.id));
  const std::optional<ImageRoi> before = queued ? *queued : entry.image_roi;
  if (before == roi) return;
  const QString id = QString::fromStdString(entry.id);
  undo_->push(new ValueCommand<std::optional<ImageRoi>>(
      roi ? tr("set the region of pose %1").arg(id) : tr("clear the region of pose %1").arg(id),
      before, roi, [this, id](const std::optional<ImageRoi>& r) { ApplyImageRoi(id, r); }));
}

void MainWindow::SetLidarRoi(int row, const std::optional<LidarBox>& box) {
  if (!session_ || row < 0 || row >= static_cast<int>(session_->dataset().poses.size())) return;
  const PoseEntry& entry = session_->dataset().poses[static_cast<size_t>(row)];
  const auto* queued = edits_.Queued<std::optional<LidarBox>>(LidarRoiKey(entry.id));
  const std::optional<LidarBox> before = queued ? *queued : entry.lidar_roi;
  if (before == box) return;
  const QString id = QString::fromStdString(entry.id);
  undo_->push(new ValueCommand<std::optional<LidarBox>>(
      box ? tr("set the lidar box of pose %1").arg(id)
          : tr("clear the lidar box of pose %1").arg(id),
      before, box, [this, id](const std::optional<LidarBox>& b) { ApplyLidarRoi(id, b); }));
}

void MainWindow::ApplyImageRoi(const QString& id, const std::optional<ImageRoi>& roi) {
  if (!session_) return;
  const std::string pose = id.toStdString();
  edits_.Push(ImageRoiKey(pose),
              RegionEdit(pose, roi, &PoseEntry::image_roi, &pipeline::Session::SetImageRoi), roi);
  SetDirty(true);
  Log(tr("pose '%1': the camera looks in %2").arg(id, Describe(roi)));
  ApplyEdits();  // now, or when the running job ends
}

void MainWindow::ApplyLidarRoi(const QString& id, const std::optional<LidarBox>& box) {
  if (!session_) return;
  const std::string pose = id.toStdString();
  edits_.Push(LidarRoiKey(pose),
              RegionEdit(pose, box, &PoseEntry::lidar_roi, &pipeline::Session::SetLidarRoi), box);
  SetDirty(true);
  Log(box ? tr("pose '%1': the lidar looks in the box from (%2, %3, %4) to (%5, %6, %7) m")
                .arg(id)
                .arg(box->min[0], 0, 'f', 2)
                .arg(box->min[1], 0, 'f', 2)
                .arg(box->min[2], 0, 'f', 2)
                .arg(box->max[0], 0, 'f', 2)
                .arg(box->max[1], 0, 'f', 2)
                .arg(box->max[2], 0, 'f', 2)
          : tr("pose '%1': the lidar box is cleared").arg(id));
  ApplyEdits();
}

void MainWindow::BuildLidarRegionControls() {
  connect(lidar_view_, &LidarView::targetPicked, this, [this](const Eigen::Vector3d& point) {
    if (session_)
      SetLidarRoi(CurrentPose(), pipeline::BoxAroundTarget(session_->dataset().target, point));
  });
  connect(lidar_view_, &LidarView::clearBoxRequested, this,
          [this] { SetLidarRoi(CurrentPose(), std::nullopt); });
}

void MainWindow::TakeSessionRois(Dataset* dataset) {
  std::vector<std::string> warnings;
  pipeline::PutSessionRegions(session_image_rois_, session_lidar_rois_, dataset, &warnings);
  for (const std::string& w : warnings) Log(tr("warning: %1").arg(QString::fromStdString(w)));
  session_image_rois_.clear();
  session_lidar_rois_.clear();
}

}  // namespace ringcal::ui
