// The centre of a hole of known radius from the board points around it, for clouds without
// layers (lidar/dense_hole.h): every place whose disc of the radius holds none of the points is as
// likely as any other (the points fall at random outside the hole), so the posterior of the centre
// is the product of each point's chance to lie outside the disc.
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
// q are the board points in the plane (taken along their beams), r the hole's radius (m).
CentrePosterior PosteriorOfCentre(const std::vector<Eigen::Vector2d>& q, const Eigen::Vector2d& c0,
                                  double r, double half_width, double step);

}  // namespace ringcal::lidar
