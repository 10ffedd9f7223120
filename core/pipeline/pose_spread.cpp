#include "pipeline/pose_spread.h"

#include <algorithm>

namespace ringcal::pipeline {

PoseSpread SpreadOf(const std::vector<const PoseState*>& used) {
  constexpr double kToDeg = 180 / M_PI;
  PoseSpread s;
  for (const PoseState* a : used) {
    s.nearest_m = std::min(s.nearest_m, a->lidar.centre.norm());
    s.farthest_m = std::max(s.farthest_m, a->lidar.centre.norm());
    for (const PoseState* b : used)
      s.normals_deg =
          std::max(s.normals_deg,
                   std::acos(std::clamp(a->lidar.normal.dot(b->lidar.normal), -1.0, 1.0)) * kToDeg);
  }
  return s;
}

}  // namespace ringcal::pipeline
