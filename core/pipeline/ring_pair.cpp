#include "pipeline/ring_pair.h"

#include <algorithm>
#include <cmath>

namespace ringcal::pipeline {

extrinsic::PosePair RingPair(const std::string& id, const lidar::LidarDetection& lidar,
                             const CameraDetection& camera, double inner_radius) {
  extrinsic::PosePair pair = extrinsic::CirclePair(id, {lidar.centre, lidar.normal, inner_radius},
                                                   {camera.centre, camera.normal, inner_radius});
  extrinsic::FeaturePair& f = pair.features.front();
  f.lidar.centre_covariance = lidar.centre_covariance;
  f.lidar.normal_covariance = lidar.normal_covariance;
  f.camera.centre_covariance = camera.centre_covariance;
  f.camera.normal_covariance = camera.normal_covariance;
  return pair;
}

void AddIntrinsicsShare(const CameraDetection& camera, const Intrinsics& k,
                        const Eigen::Matrix4d& k_cov, bool one_focal, const TargetSpec& target,
                        const CameraDetectionOptions& options, extrinsic::Feature* feature) {
  Eigen::Matrix<double, 3, 4> Jc = Eigen::Matrix<double, 3, 4>::Zero(), Jn = Jc;
  for (int i = 0; i < 4; ++i) {
    const double sigma = std::sqrt(std::max(0.0, k_cov(i, i)));
    if (!(sigma > 0) || (i == 1 && one_focal)) continue;
    CameraDetection moved[2] = {camera, camera};
    for (int side = 0; side < 2; ++side) {
      Intrinsics K = k;
      double* values[] = {&K.fx, &K.fy, &K.cx, &K.cy};
      *values[i] += side == 0 ? sigma : -sigma;
      if (i == 0 && one_focal) K.fy += side == 0 ? sigma : -sigma;
      EstimateCameraPose(K, target, &moved[side], options);
      if (!moved[side].usable) return;
    }
    Jc.col(i) = (moved[0].centre - moved[1].centre) / (2 * sigma);
    Jn.col(i) = (moved[0].normal - moved[1].normal) / (2 * sigma);
  }
  Eigen::Matrix4d K_cov = k_cov;
  if (one_focal) {  // fy is fx: its column is in fx's
    K_cov.row(1).setZero();
    K_cov.col(1).setZero();
  }
  feature->shared_covariance = Jc * K_cov * Jc.transpose();
  feature->shared_normal_covariance = Jn * K_cov * Jn.transpose();
}

}  // namespace ringcal::pipeline
