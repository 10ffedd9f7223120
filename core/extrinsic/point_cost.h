// The refinement's cost (paper eq. 20, and its kin for planes and edges): a match's residual
// P (c - T l) (extrinsic/matches.h) times the square root of its robust weight. Pose block:
// [qx qy qz qw tx ty tz] (an Eigen quaternion and a translation, on the SE(3) manifold).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ringcal::extrinsic {

struct MatchedPointCost {
  MatchedPointCost(const Eigen::Vector3d& lidar, const Eigen::Vector3d& camera,
                   const Eigen::Matrix3d& projector, double sqrt_weight)
      : l_(lidar), c_(camera), p_(projector), s_(sqrt_weight) {}

  template <typename T>
  bool operator()(const T* pose, T* r) const {
    const Eigen::Quaternion<T> q(pose[3], pose[0], pose[1], pose[2]);
    const Eigen::Matrix<T, 3, 1> p = q * l_.cast<T>();
    Eigen::Matrix<T, 3, 1> e;
    for (int i = 0; i < 3; ++i) e(i) = T(c_(i)) - (p(i) + pose[4 + i]);
    const Eigen::Matrix<T, 3, 1> kept = p_.cast<T>() * e;
    for (int i = 0; i < 3; ++i) r[i] = T(s_) * kept(i);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& lidar, const Eigen::Vector3d& camera,
                                     const Eigen::Matrix3d& projector, double sqrt_weight) {
    return new ceres::AutoDiffCostFunction<MatchedPointCost, 3, 7>(
        new MatchedPointCost(lidar, camera, projector, sqrt_weight));
  }

 private:
  Eigen::Vector3d l_, c_;
  Eigen::Matrix3d p_;
  double s_;
};

}  // namespace ringcal::extrinsic
