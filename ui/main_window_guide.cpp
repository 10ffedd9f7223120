// The workbench's "what next" line over the results: what the user can do from where they are.
#include <QLabel>
#include <algorithm>
#include <cmath>
#include <vector>

#include "job_runner.h"
#include "main_window.h"
#include "pipeline/pose_spread.h"
#include "pose_advice.h"

namespace ringcal::ui {

QString PoseToAdd(const std::vector<const pipeline::PoseState*>& used) {
  if (used.size() < 2) return {};  // a spread needs a pair
  const pipeline::PoseSpread spread = pipeline::SpreadOf(used);
  if (spread.NormalsTooAlike())
    return QObject::tr(
               "The boards all face nearly the same way (within %1 deg): add a pose with "
               "the board turned left or right, or tilted.")
        .arg(spread.normals_deg, 0, 'f', 0);
  if (spread.RangesTooAlike())
    return QObject::tr("The targets all stand %1 to %2 m away: add a pose nearer or farther.")
        .arg(spread.nearest_m, 0, 'f', 1)
        .arg(spread.farthest_m, 0, 'f', 1);
  return {};
}

QString NextPoseSentence(const extrinsic::NextPoseHint& h) {
  constexpr double kToDeg = 180 / M_PI;
  const QString turn = h.FacesTheLidar()
                           ? QObject::tr("facing the lidar")
                           : QObject::tr("its face turned %1 deg to the %2")
                                 .arg(std::abs(h.yaw) * kToDeg, 0, 'f', 0)
                                 .arg(h.yaw > 0 ? QObject::tr("right") : QObject::tr("left"));
  const QString tip = h.Upright()
                          ? QObject::tr("upright")
                          : QObject::tr("tipped %1 deg %2")
                                .arg(std::abs(h.pitch) * kToDeg, 0, 'f', 0)
                                .arg(h.pitch > 0 ? QObject::tr("back") : QObject::tr("forward"));
  const QString bearing =
      h.Ahead() ? QObject::tr("straight ahead")
                : QObject::tr("%1 deg to the %2")
                      .arg(std::abs(h.bearing) * kToDeg, 0, 'f', 0)
                      .arg(h.bearing >= 0 ? QObject::tr("left") : QObject::tr("right"));
  return QObject::tr(
             "Next pose: the board %1 m away, %2, %3 m %4 the lidar, %5, "
             "%6, would take the worst axis, %7, from %8 to %9 mm of 1-sigma.")
      .arg(h.distance, 0, 'f', 1)
      .arg(bearing)
      .arg(std::abs(h.height), 0, 'f', 2)
      .arg(h.height >= 0 ? QObject::tr("above") : QObject::tr("below"))
      .arg(turn, tip, QString::fromUtf8(extrinsic::AxisName(h.axis)))
      .arg(1000 * h.sigma_now, 0, 'f', 2)
      .arg(1000 * h.sigma_after, 0, 'f', 2);
}

void MainWindow::Guide() {
  QString text;
  if (!session_) {
    text = tr("Open a dataset (Ctrl+O), a session (Ctrl+Shift+O) or the sample data to begin.");
  } else if (jobs_->busy()) {
    text = tr("Working: the progress is in the status bar (Cancel stops it).");
  } else if (!last_solve_.result && last_solve_.summary.Refused()) {
    text =
        tr("Calibration refused (why: below). Red rows disagree: untick or retake them, or "
           "add poses, then Calibrate again.");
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
    // The solver's hint, from the detections' covariances; without them, the rule of thumb.
    const QString add = last_solve_.summary.next_pose
                            ? NextPoseSentence(*last_solve_.summary.next_pose)
                            : PoseToAdd(in_use);
    if (!add.isEmpty()) text += " " + add;
  }
  guidance_->setText(text);
  guidance_->setToolTip(text);
  // A word-wrapped label in the results column is laid out one line high; give it the lines its
  // text needs at its width.
  guidance_->setMinimumHeight(guidance_->heightForWidth(std::max(guidance_->width(), 200)));
}

}  // namespace ringcal::ui
