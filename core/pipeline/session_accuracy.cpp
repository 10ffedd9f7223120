// Session: how accurate a kept result is, in terms its user can check (extrinsic/accuracy.h), and
// which pose would sharpen it most (extrinsic/next_pose.h). Both need the camera's lens, which the
// solver does not know.

#include "pipeline/session.h"

namespace ringcal::pipeline {

void Session::Assess(const std::vector<extrinsic::PosePair>& used,
                     extrinsic::CalibrateSummary* s) const {
  std::vector<extrinsic::Prediction> predictions;
  for (const extrinsic::PoseVerdict& v : s->poses)
    if (v.used && v.loo_prediction) predictions.push_back(*v.loo_prediction);
  extrinsic::Accuracy a = extrinsic::PredictionAccuracy(predictions, &intrinsics_);
  if (s->covariance) {
    a.ranges = extrinsic::RangeMisplacement(s->T_camera_lidar, *s->covariance, intrinsics_);
    // The whole ring must stay in the image; a board's outline is not a circle (no hint yet).
    s->next_pose = extrinsic::SuggestNextPose(used, s->T_camera_lidar, *s->covariance, intrinsics_,
                                              dataset_.target.outer_radius);
  }
  if (a.predicted_poses > 0 || !a.ranges.empty()) s->accuracy = a;
}

}  // namespace ringcal::pipeline
