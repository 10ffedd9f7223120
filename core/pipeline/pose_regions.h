// Regions of interest made from what the user points at: the lidar's box around a point picked
// on the target in the 3D view.
#pragma once

#include <Eigen/Core>
#include <vector>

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

// m: points along the click's ray within this depth of the point picked are the picked surface
// (a board's thickness and a lidar's range noise, several times over).
constexpr double kPickDepthWindow = 0.1;
// A surface holds the ray inside it (the ray passes through its hole) when its points near the
// ray lie on both sides of it: no empty sector around the ray wider than this, deg. A surface
// beside the ray (the ground in front of a board) leaves more than half a turn empty; a ring's
// points straddle it, even where only a few scan layers cross it (the sample's 4 layers, seen
// from above, leave 165 deg).
constexpr double kPickMaxGapDeg = 175.0;
constexpr int kPickMinPoints = 4;  // points that make a surface around the ray

// What a click in the 3D view points at: `picked` is the scan point the view found on the ray
// from `eye` (the view's camera, lidar frame) through the click. A click in the ring's hole picks
// what lies behind the target (a wall, the ground); the target is then the nearest surface in
// front of `picked` whose points within the ring's outer radius of the ray surround it
// (kPickMaxGapDeg), taken over the ring's diameter in depth from the nearest of them (a ring
// turned up to 45 deg from the ray spans no more), and the point returned lies on the ray at
// their mean depth. Otherwise, and for a target without a hole, `picked`.
Eigen::Vector3d TargetAlongRay(const std::vector<Eigen::Vector3d>& points,
                               const Eigen::Vector3d& eye, const Eigen::Vector3d& picked,
                               const TargetSpec& target);

}  // namespace ringcal::pipeline
