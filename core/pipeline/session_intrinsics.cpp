// Session: the camera intrinsics estimated from the rings of every pose (one-focal or two-focal),
// then each pose's circle in the camera frame from them.
#include <algorithm>
#include <sstream>

#include "common/log.h"
#include "extrinsic/refine.h"
#include "geometry/rotation.h"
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
  o.model = model_ == IntrinsicsSource::kJoint ? IntrinsicsSource::kTwoFocal : model_;
  o.principal_point = HeldPrincipalPoint();
  o.image_width = intrinsics_.image_width;
  o.image_height = intrinsics_.image_height;
  o.outer_radius = dataset_.target.outer_radius;
  o.inner_radius = dataset_.target.inner_radius;
  estimate_ = EstimateIntrinsicsFromRings(views, o);
  joint_.reset();
  if (estimate_->usable) {
    LogInfo(FormatIntrinsicsEstimate(o.model, *estimate_));
    UseIntrinsics(estimate_->intrinsics);
    return;
  }
  LogError("camera intrinsics from the target: " + estimate_->verdict);
  for (PoseState& p : poses_) {
    if (!p.load_error.empty() || !p.camera.ring_measured) continue;
    p.camera.Refuse(
        estimate_->code == ReasonCode::kUnspecified ? ReasonCode::kTooFewPoses : estimate_->code,
        "the camera intrinsics could not be estimated from the target: " + estimate_->verdict);
  }
}

void Session::UseIntrinsics(const Intrinsics& k) {
  const int w = intrinsics_.image_width, h = intrinsics_.image_height;
  // The rings' ellipses were fitted through the distortion of the moment: through another one
  // (the joint refinement's k1, k2, or none again) they are fitted again from their edge points.
  const bool refit = k.lens == LensModel::kPinhole && k.distortion != intrinsics_.distortion;
  intrinsics_ = k;
  if (w > 0) intrinsics_.image_width = w;
  if (h > 0) intrinsics_.image_height = h;
  for (PoseState& p : poses_) {
    if (!p.load_error.empty()) continue;
    if (refit) RefitCameraRing(intrinsics_, &p.camera, options_.camera);
    if (p.camera.ring_measured)
      EstimateCameraPose(intrinsics_, dataset_.target, &p.camera, options_.camera);
  }
}

std::optional<Eigen::Matrix<double, 6, 6>> Session::IntrinsicsCovariance(
    const std::vector<extrinsic::PosePair>& used, const Rigid3& T,
    const Eigen::Matrix4d& k_covariance) const {
  // First order: each of fx, fy, cx, cy moved by its 1-sigma either way, every used pose's
  // camera circle taken again with it and the transform refined again from T gives that
  // parameter's column of dT/dK; then J Sigma_K J^T. One-focal moves fx and fy together, as the
  // model has them.
  auto solve_with = [&](int k, double step) -> std::optional<Rigid3> {
    Intrinsics K = intrinsics_;
    double* values[] = {&K.fx, &K.fy, &K.cx, &K.cy};
    *values[k] += step;
    if (k == 0 && model_ == IntrinsicsSource::kOneFocal) K.fy += step;
    std::vector<extrinsic::PosePair> moved = used;
    for (extrinsic::PosePair& pair : moved) {
      auto p = std::find_if(poses_.begin(), poses_.end(),
                            [&](const PoseState& s) { return s.id == pair.id; });
      if (p == poses_.end()) return std::nullopt;
      CameraDetection camera = p->camera;
      EstimateCameraPose(K, dataset_.target, &camera, options_.camera);
      if (!camera.usable) return std::nullopt;
      pair.features[0].camera.centre = camera.centre;  // the ring's one feature, its hole
      pair.features[0].camera.normal = camera.normal;
    }
    const extrinsic::RefineSummary r = extrinsic::RefineExtrinsic(moved, T, options_.solver.refine);
    if (!r.usable) return std::nullopt;
    return r.T_camera_lidar;
  };
  auto delta = [&](const Rigid3& moved) {
    Eigen::Matrix<double, 6, 1> d;
    d.head<3>() = RotationVectorFromMatrix(T.RotationMatrix().transpose() * moved.RotationMatrix());
    d.tail<3>() = moved.translation() - T.translation();
    return d;
  };
  Eigen::Matrix<double, 6, 4> J = Eigen::Matrix<double, 6, 4>::Zero();
  for (int k = 0; k < 4; ++k) {
    const double sigma = std::sqrt(std::max(0.0, k_covariance(k, k)));
    if (!(sigma > 0) || (k == 1 && model_ == IntrinsicsSource::kOneFocal)) continue;
    const auto plus = solve_with(k, sigma), minus = solve_with(k, -sigma);
    if (!plus || !minus) return std::nullopt;
    J.col(k) = (delta(*plus) - delta(*minus)) / (2 * sigma);
  }
  Eigen::Matrix4d K_cov = k_covariance;
  if (model_ == IntrinsicsSource::kOneFocal) {  // fy is fx: its column is in fx's
    K_cov.row(1).setZero();
    K_cov.col(1).setZero();
  }
  const Eigen::Matrix<double, 6, 6> cov = J * K_cov * J.transpose();
  return cov;
}

}  // namespace ringcal::pipeline
