#include "pipeline/ring_pair.h"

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

}  // namespace ringcal::pipeline
