// The known rectangle of a plain board fitted in its plane to the board's edge points (paper
// eqs. 7-8 in spirit: the lidar's border points against the known shape, here a W x H rectangle
// instead of the hole's circle). Ceres, with a Huber loss; the board's own points must lie
// inside it. The rectangle's 180 deg symmetry leaves its frame's x and y signs to the fit; the
// solver never depends on them (it matches points to the nearest edge).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/verdict.h"
#include "lidar/hole_border.h"

namespace ringcal::lidar {

struct RectangleFit : Verdict {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();       // lidar frame, in the plane
  Eigen::Vector3d axis_width = Eigen::Vector3d::Zero();   // unit, along the board's width
  Eigen::Vector3d axis_height = Eigen::Vector3d::Zero();  // unit, along its height
  std::array<Eigen::Vector3d, 4> corners{};               // in turn around the board
  std::vector<double> residuals;  // each edge point's distance to the rectangle's sides, m
  double edge_rms = 0;            // m, of the residuals
};

// edges: the board's edge points, on the plane; inside: its points moved onto the plane (a few
// hundred at most).
RectangleFit FitBoardRectangle(const PlaneFit& plane, const std::vector<Eigen::Vector3d>& edges,
                               const std::vector<Eigen::Vector3d>& inside, double width,
                               double height);

}  // namespace ringcal::lidar
