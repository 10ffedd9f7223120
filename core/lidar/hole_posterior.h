// The centre of a hole of known radius from the board points around it, for clouds without
// layers (lidar/dense_hole.h): every place whose disc of the radius holds none of the board points
// and all of the beams that went through the board's plane to something behind it is as likely as
// any other (where the beams fall does not depend on where the hole is), so the posterior of the
// centre is the product of each board point's chance to lie outside the disc and each beam
// through's chance to pass inside it.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ringcal::lidar {

struct CentrePosterior {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();        // in the plane's coordinates, m
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // m^2
  bool clipped = false;  // its mass reaches the grid's edge: the grid missed part of it
};

// The posterior's mean and covariance on a grid `half_width` each way around c0 in `step` steps;
// q are the board points in the plane (taken along their beams), through the beams that crossed
// the plane within the board and returned from behind it (where they crossed), r the hole's
// radius (m).
CentrePosterior PosteriorOfCentre(const std::vector<Eigen::Vector2d>& q,
                                  const std::vector<Eigen::Vector2d>& through,
                                  const Eigen::Vector2d& c0, double r, double half_width,
                                  double step);

}  // namespace ringcal::lidar
