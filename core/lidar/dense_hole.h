// The hole in a cloud without layers: the integrated scans of a non-repetitive lidar (Livox),
// whose beams draw a rosette rather than rows. There are no gaps along layers to follow; instead
// the board is a plane of its size among the planes of the cloud, and the hole is the empty disc
// in the board's points, projected along their beams onto the board plane.
#pragma once

#include <vector>

#include "lidar/beams.h"
#include "lidar/lidar_detector.h"

namespace ringcal::lidar {

// The pose's verdict, as DetectLidarTarget gives it. Border points: in each of 72 directions from
// the hole's centre, the board point nearest the edge, moved toward the centre by the gap
// expected between the edge and the first point beyond it (for points spread at the density
// measured just outside the edge in that direction); that gap is also its sigma.
LidarDetection DetectDenseHole(const std::vector<Beam>& beams, const TargetSpec& target,
                               const LidarDetectionOptions& options);

}  // namespace ringcal::lidar
