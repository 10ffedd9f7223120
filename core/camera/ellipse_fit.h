// Ellipse fitting: the algebraic direct fit (Fitzgibbon, Pilu and Fisher) as a start, then the
// geometric least-squares fit of Gander, Golub and Strebel: minimise the sum of squared
// orthogonal distances over the ellipse's five parameters and one parameter per point.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "camera/ellipse.h"

namespace ringcal {

// Direct least-squares fit (always an ellipse); nullopt for fewer than 5 points or degenerate ones.
std::optional<Ellipse> FitEllipseAlgebraic(const std::vector<Eigen::Vector2d>& points);

struct EllipseFitOptions {
  int max_iterations = 50;  // Ceres' iterations at most: a cap on a fit that does not settle
  double huber_px = 0;      // > 0: Huber loss of this scale (pixels) against stray points
  // Semi-axes at most this times the diagonal of the points' bounding box (0 = unbounded). Points
  // covering a third of an ellipse or more span a box whose diagonal is at least 1.5 times its
  // semi-major axis, so 0.75 holds for them; on shorter arcs it would bias the fit.
  double max_axis_per_extent = 0.75;
  bool Check(std::string* why) const;
};

// Geometric fit started from `start` (the algebraic fit when absent), its bias removed as the
// options say.
std::optional<Ellipse> FitEllipseGeometric(const std::vector<Eigen::Vector2d>& points,
                                           const std::optional<Ellipse>& start = std::nullopt,
                                           const EllipseFitOptions& options = {});

}  // namespace ringcal
