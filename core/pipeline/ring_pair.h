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

// With the intrinsics `k` estimated (covariance `k_cov` of fx, fy, cx, cy; `one_focal`: fy is
// fx), the part of a camera circle's covariance every pose shares: first order, numerically, each
// intrinsic moved by its 1-sigma either way and the circle taken again with it. Left out (the
// consistency gate is then the stricter) when a moved circle cannot be taken.
void AddIntrinsicsShare(const CameraDetection& camera, const Intrinsics& k,
                        const Eigen::Matrix4d& k_cov, bool one_focal, const TargetSpec& target,
                        const CameraDetectionOptions& options, extrinsic::Feature* feature);

}  // namespace ringcal::pipeline
