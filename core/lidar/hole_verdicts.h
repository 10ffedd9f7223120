// The verdicts both hole extractors give (along layers, lidar_detector.cpp; as the empty disc of
// a board, dense_hole.cpp), written once.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "domain/dataset.h"
#include "lidar/circle_fit.h"
#include "lidar/lidar_detector.h"

namespace ringcal::lidar {

// Half the diagonal of the target's board (m); a board of 3 outer radii square when the manifest
// gives no size.
double BoardHalfDiagonal(const TargetSpec& target);

// "1.23 cm", for messages.
std::string Centimetres(double m);

// Why the fitted circle cannot be the target's hole (kSizeMisfit: a radius misfit beyond the
// user's tolerance and 3 of the free radius's own sigmas; kNotConverged: a fit that did not
// converge; kPoorFit: border points that scatter by more than scatter_limit, m), or usable.
Verdict CircleVerdict(const CircleFitResult& fit, const TargetSpec& target,
                      const LidarDetectionOptions& options, double scatter_limit);

// Two holes of the target's radius on two boards (`usable`: the centres of every candidate that
// passed): which one is the target, the lidar cannot tell, and a wrong guess pairs the camera's
// ring with the other board. Refuses *best then, naming both.
void RefuseASecondHole(const std::vector<Eigen::Vector3d>& usable, const TargetSpec& target,
                       LidarDetection* best);

}  // namespace ringcal::lidar
