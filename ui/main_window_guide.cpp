// The workbench's "what next" line over the results: what the user can do from where they are.
#include <QLabel>
#include <algorithm>
#include <cmath>
#include <vector>

#include "job_runner.h"
#include "main_window.h"
#include "pose_advice.h"

namespace ringcal::ui {

namespace {

// Below these the used poses leave a direction of the transform to few, similar views: the
// rotation about the boards' common normal rests on the circles' centres alone when every board
// faces the same way, and the translation along the range on one distance.
constexpr double kMinNormalSpreadDeg = 15;  // largest angle between two used poses' normals
constexpr double kMinRangeSpreadM = 1.0;    // farthest minus nearest used target

}  // namespace

QString PoseToAdd(const std::vector<const pipeline::PoseState*>& used) {
  if (used.size() < 2) return {};
  double spread = 0, near = INFINITY, far = 0;
  for (const pipeline::PoseState* a : used) {
    near = std::min(near, a->lidar.centre.norm());
    far = std::max(far, a->lidar.centre.norm());
    for (const pipeline::PoseState* b : used)
      spread =
          std::max(spread, std::acos(std::clamp(a->lidar.normal.dot(b->lidar.normal), -1.0, 1.0)) *
                               180 / M_PI);
  }
  if (spread < kMinNormalSpreadDeg)
    return QObject::tr(
               "The boards all face nearly the same way (within %1 deg): add a pose with "
               "the board turned left or right, or tilted.")
        .arg(spread, 0, 'f', 0);
  if (far - near < kMinRangeSpreadM)
    return QObject::tr("The targets all stand %1 to %2 m away: add a pose nearer or farther.")
        .arg(near, 0, 'f', 1)
        .arg(far, 0, 'f', 1);
  return {};
}

void MainWindow::Guide() {
  QString text;
  if (!session_) {
    text = tr("Open a dataset (Ctrl+O), a session (Ctrl+Shift+O) or the sample data to begin.");
  } else if (jobs_->busy()) {
    text = tr("Working: the progress is in the status bar (Cancel stops it).");
  } else if (!last_solve_.result) {
    const auto& poses = session_->poses();
    int detected = 0, usable = 0;
    for (const pipeline::PoseState& p : poses) {
      detected += p.detected;
      usable += p.Usable() && !session_->rejected().count(p.id);
    }
    const int needed = session_->options().solver.min_poses;
    const int total = static_cast<int>(poses.size());
    if (detected < total)
      text = tr("%1 of %2 poses detected: Calibrate (Ctrl+R) detects the rest and solves.")
                 .arg(detected)
                 .arg(total);
    else if (usable < needed)
      text = tr("Only %1 usable pose(s) of %2, %3 needed: the Camera and Lidar cells' tooltips "
                "say why each failed; add poses or fix them.")
                 .arg(usable)
                 .arg(total)
                 .arg(needed);
    else
      text = tr("%1 of %2 poses usable. Look them over (Alt+Down for the next), untick any that "
                "looks wrong, then Calibrate (Ctrl+R).")
                 .arg(usable)
                 .arg(total);
  } else {
    int used = 0, left_out = 0;
    for (const extrinsic::PoseVerdict& v : last_solve_.summary.poses) {
      used += v.used;
      left_out += !v.used && !session_->rejected().count(v.id);
    }
    const int warnings = static_cast<int>(last_solve_.summary.warnings.size());
    if (warnings > 0)
      text = tr("Calibrated from %1 poses, with %2 warning(s) below: they say which poses to add "
                "or retake. Then check the Overlay tab and export (Ctrl+E).")
                 .arg(used)
                 .arg(warnings);
    else if (left_out > 0)
      text =
          tr("Calibrated from %1 poses; %2 left out (the tinted rows say why). Check the lidar "
             "over each image (Overlay tab), then export (Ctrl+E) and save the session (Ctrl+S).")
              .arg(used)
              .arg(left_out);
    else
      text = tr("Calibrated from %1 poses. Check the lidar over each image (Overlay tab), then "
                "export (Ctrl+E) and save the session (Ctrl+S).")
                 .arg(used);
    std::vector<const pipeline::PoseState*> in_use;
    for (const extrinsic::PoseVerdict& v : last_solve_.summary.poses)
      for (const pipeline::PoseState& p : session_->poses())
        if (v.used && p.id == v.id && p.lidar.usable) in_use.push_back(&p);
    const QString add = PoseToAdd(in_use);
    if (!add.isEmpty()) text += " " + add;
  }
  guidance_->setText(text);
}

}  // namespace ringcal::ui
