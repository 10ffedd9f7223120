// Session: the trust gates on the final solve. A calibration that cannot be trusted is refused,
// not presented with a warning: the poses disagree beyond their detections' uncertainty (after
// the joint refinement, which can remove an intrinsics error every pose shares), or the result's
// 1-sigma lets it lie further off than CalibrateOptions::max_translation_sigma allows.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/log.h"
#include "pipeline/session.h"
#include "pipeline/summary_text.h"

namespace ringcal::pipeline {

namespace {

// The share of the result's variance from the intrinsics refitted on the corners above which the
// refit is named as what makes the result too uncertain: then more poses would help less than a
// camera file that fits.
constexpr double kRefitBlameShare = 0.5;
// How far a refused result "may be off", in its 1-sigma: 3, which a normal error exceeds once in
// 370 tries.
constexpr double kMayBeOffSigmas = 3;

size_t UsedCount(const extrinsic::CalibrateSummary& s) {
  return static_cast<size_t>(std::count_if(s.poses.begin(), s.poses.end(),
                                           [](const extrinsic::PoseVerdict& v) { return v.used; }));
}

}  // namespace

bool Session::RefuseInconsistent(extrinsic::CalibrateSummary* s) const {
  if (!options_.solver.refuse_inconsistent) return false;
  const extrinsic::ConsistencyTest& t = s->consistency;
  if (!t.tested || t.consistent) return false;
  // Down to min_poses, no consistent set is left; more, it is refused when it matters.
  const bool at_minimum = static_cast<int>(UsedCount(*s)) <= options_.solver.min_poses;
  if (!at_minimum && !extrinsic::InconsistencyMatters(*s, options_.solver)) return false;
  std::string why = s->inconsistency;
  if (why.empty()) {  // consistent under the point solve, not under the joint one
    char text[300];
    std::snprintf(text, sizeof text,
                  "the poses disagree: their residuals (RMS %.1f cm over %zu poses) are beyond "
                  "what their detections' uncertainty explains (chi-square %.1f over %d degrees "
                  "of freedom, at most %.1f)",
                  100 * s->residual_rms, UsedCount(*s), t.chi2, t.dof, t.limit);
    why = text;
  }
  if (given_ && model_ == IntrinsicsSource::kGiven)
    why +=
        "; if the intrinsics file may be wrong, the joint camera model (--camera-model joint) "
        "checks it against the lidar";
  s->outcome = extrinsic::CalibrateSummary::Outcome::kInconsistent;
  s->code = ReasonCode::kDisagrees;
  s->message = why;
  for (extrinsic::PoseVerdict& v : s->poses) v.used = false;
  LogWarning("calibration refused: " + why);
  return true;
}

bool Session::RefuseUncertain(extrinsic::CalibrateSummary* s) const {
  // Without a covariance (a board set of fewer than 7 poses) there is nothing to gate on; the
  // summary says the 1-sigma is missing.
  const double max_sigma = options_.solver.max_translation_sigma;
  if (!(max_sigma > 0) || !s->covariance) return false;
  const double sigma = std::sqrt(s->covariance->bottomRightCorner<3, 3>().trace());
  if (sigma <= max_sigma) return false;
  char text[500];
  // More than half its variance from the intrinsics refitted on the corners (the camera file
  // refuted by them): more poses would not help as a camera file that fits would.
  const bool from_refit =
      corner_share_sigma_ * corner_share_sigma_ > kRefitBlameShare * sigma * sigma;
  std::snprintf(text, sizeof text,
                "the result is too uncertain to use: its translation 1-sigma is %.1f mm (over x, "
                "y and z), above the %.1f mm allowed (--max-sigma), so it may be %.0f mm off: %s",
                1000 * sigma, 1000 * max_sigma, 1000 * kMayBeOffSigmas * sigma,
                from_refit ? "most of it from the intrinsics refitted on the chessboard's corners, "
                             "which refute the camera file; calibrate the camera again (ringcal "
                             "intrinsics, on views tilted and across the image) and name that file"
                           : "add poses, nearer and spread across the field of view, or tilted");
  s->outcome = extrinsic::CalibrateSummary::Outcome::kTooUncertain;
  s->code = ReasonCode::kTooUncertain;
  s->message = text;
  if (s->next_pose)
    s->message += "; the pose that would help most: " + DescribeNextPose(*s->next_pose);
  LogWarning(std::string("calibration refused: ") + text);
  return true;
}

}  // namespace ringcal::pipeline
