// The workbench's "what next" line over the results: what the user can do from where they are.
#include <QLabel>

#include "job_runner.h"
#include "main_window.h"

namespace ringcal::ui {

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
  }
  guidance_->setText(text);
}

}  // namespace ringcal::ui
