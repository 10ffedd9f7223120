// Session: the camera intrinsics estimated from the rings of every pose (one-focal or two-focal),
// then each pose's circle in the camera frame from them.
#include <sstream>

#include "common/log.h"
#include "pipeline/session.h"
#include "pipeline/summary_text.h"

namespace ringcal::pipeline {

std::optional<Eigen::Vector2d> Session::HeldPrincipalPoint() const {
  switch (options_.principal_point) {
    case PrincipalPoint::kFree:
      return std::nullopt;
    case PrincipalPoint::kAuto:
    case PrincipalPoint::kGiven:
      if (given_) return Eigen::Vector2d(given_->cx, given_->cy);
      return std::nullopt;
    case PrincipalPoint::kCentre:
      return Eigen::Vector2d(intrinsics_.image_width - 1, intrinsics_.image_height - 1) / 2;
    case PrincipalPoint::kValue:
      return options_.principal_point_value;
  }
  return std::nullopt;
}

void Session::EstimateIntrinsics(const ProgressFn& progress) {
  std::vector<RingView> views;
  for (const PoseState& p : poses_) {
    if (!p.load_error.empty() || !p.camera.ring_measured) continue;
    if (intrinsics_.image_width == 0) {
      intrinsics_.image_width = p.camera.image_width;
      intrinsics_.image_height = p.camera.image_height;
    }
    views.push_back(
        {p.id, p.camera.outer, p.camera.inner, p.camera.outer_ideal, p.camera.inner_ideal});
  }
  if (progress)
    progress("estimating the camera intrinsics from " + std::to_string(views.size()) + " views",
             1.0);
  TargetIntrinsicsOptions o;
  o.model = model_;
  o.principal_point = HeldPrincipalPoint();
  o.image_width = intrinsics_.image_width;
  o.image_height = intrinsics_.image_height;
  o.outer_radius = dataset_.target.outer_radius;
  o.inner_radius = dataset_.target.inner_radius;
  estimate_ = EstimateIntrinsicsFromRings(views, o);
  if (estimate_->ok) {
    const int w = intrinsics_.image_width, h = intrinsics_.image_height;
    intrinsics_ = estimate_->intrinsics;
    intrinsics_.image_width = w;
    intrinsics_.image_height = h;
  }
  if (estimate_->ok)
    LogInfo(FormatIntrinsicsEstimate(model_, *estimate_));
  else
    LogError("camera intrinsics from the target: " + estimate_->why);
  for (PoseState& p : poses_) {
    if (!p.load_error.empty() || !p.camera.ring_measured) continue;
    if (estimate_->ok) {
      EstimateCameraPose(intrinsics_, dataset_.target, &p.camera);
    } else {
      p.camera.usable = false;
      p.camera.verdict =
          "the camera intrinsics could not be estimated from the target: " + estimate_->why;
    }
  }
}

}  // namespace ringcal::pipeline
