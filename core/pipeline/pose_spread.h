// How much the used poses vary: the largest angle between two of their lidar normals and the
// nearest and farthest target. Too little of either leaves a direction of the transform to few,
// similar views; the workbench then asks for the pose that is missing.
#pragma once

#include <cmath>
#include <vector>

#include "pipeline/session.h"

namespace ringcal::pipeline {

// Below these the used poses leave a direction of the transform to few, similar views: the
// rotation about the boards' common normal rests on the circles' centres alone when every board
// faces the same way, and the translation along the range on one distance.
constexpr double kMinNormalSpreadDeg = 15;  // largest angle between two used poses' normals
constexpr double kMinRangeSpreadM = 1.0;    // farthest minus nearest used target

struct PoseSpread {
  double normals_deg = 0;                       // largest angle between two lidar normals
  double nearest_m = INFINITY, farthest_m = 0;  // the targets' ranges from the lidar
  bool NormalsTooAlike() const { return normals_deg < kMinNormalSpreadDeg; }
  bool RangesTooAlike() const { return farthest_m - nearest_m < kMinRangeSpreadM; }
};

// The spread of the poses' lidar circles (or boards).
PoseSpread SpreadOf(const std::vector<const PoseState*>& used);

}  // namespace ringcal::pipeline
