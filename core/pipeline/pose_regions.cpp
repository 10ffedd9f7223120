#include "pipeline/pose_regions.h"

#include "lidar/hole_verdicts.h"

namespace ringcal::pipeline {

LidarBox BoxAroundTarget(const TargetSpec& target, const Eigen::Vector3d& point) {
  const double half = lidar::BoardHalfDiagonal(target) + kPickedBoxMargin;
  LidarBox box;
  for (int i = 0; i < 3; ++i) {
    box.min[static_cast<size_t>(i)] = point[i] - half;
    box.max[static_cast<size_t>(i)] = point[i] + half;
  }
  return box;
}

}  // namespace ringcal::pipeline
