// The hole in a cloud without layers: the integrated scans of a non-repetitive lidar (Livox),
// whose beams draw a rosette rather than rows. There are no gaps along layers to follow; instead
// the board is a plane of its size among the planes of the cloud, and the hole is the disc that
// holds none of the board's points (projected along their beams onto the board plane) and all the
// beams that went through the board to what is behind it.
#pragma once

#include <vector>

#include "lidar/beams.h"
#include "lidar/lidar_detector.h"

namespace ringcal::lidar {

// The pose's verdict, as DetectLidarTarget gives it. The hole's centre is the posterior of the
// board points outside it and the beams that went through it (lidar/hole_posterior.h); its border
// points for the plane and the radius check are lidar/dense_border.h's.
LidarDetection DetectDenseHole(const std::vector<Beam>& beams, const TargetSpec& target,
                               const LidarDetectionOptions& options);

}  // namespace ringcal::lidar
