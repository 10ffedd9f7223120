// Regions of interest made from what the user points at: the lidar's box around a point picked
// on the target in the 3D view.
#pragma once

#include <Eigen/Core>

#include "domain/dataset.h"
#include "domain/target.h"

namespace ringcal::pipeline {

// m: what the box around a picked point leaves beyond the board's half-diagonal each way, for a
// click a little off the hole's centre.
constexpr double kPickedBoxMargin = 0.1;

// A cube around `point` (lidar frame, m) that holds the whole board when the point is near its
// hole, and little beside it: half the board's diagonal (lidar::BoardHalfDiagonal) and
// kPickedBoxMargin each way.
LidarBox BoxAroundTarget(const TargetSpec& target, const Eigen::Vector3d& point);

}  // namespace ringcal::pipeline
