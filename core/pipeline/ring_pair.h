// The ring's feature pair of one pose as the solver takes it: both sensors' circles at the
// target's inner radius, each with its detection's covariances (which the consistency gate and
// the covariance-weighted solve read). The session builds its pairs here, and so do the
// benchmarks and tests that solve detections, so that they solve what the product solves.
#pragma once

#include <string>

#include "camera/camera_detector.h"
#include "extrinsic/pose_pair.h"
#include "lidar/lidar_detector.h"

namespace ringcal::pipeline {

extrinsic::PosePair RingPair(const std::string& id, const lidar::LidarDetection& lidar,
                             const CameraDetection& camera, double inner_radius);

}  // namespace ringcal::pipeline
