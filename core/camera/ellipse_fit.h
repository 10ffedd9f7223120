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
  int max_iterations = 50;
  double huber_px = 0;  // > 0: Huber loss of this scale (pixels) against stray points
  // Semi-axes at most this times the diagonal of the points' bounding box (0 = unbounded). Points
  // covering a third of an ellipse or more span a box whose diagonal is at least 1.5 times its
  // semi-major axis, so 0.75 holds for them; on shorter arcs it would bias the fit.
  double max_axis_per_extent = 0.75;
  // Subtract the fit's second-order bias (camera/ellipse_bias.h) from the result. Squared loss
  // only: with a Huber loss the fit is left as it is.
  bool correct_bias = true;
  // With correct_bias, on points covering less than 270 deg of the ellipse (judged on the
  // corrected fit): the result is halfway between the corrected fit and the Jeffreys-penalised
  // one (camera/ellipse_penalised.h). On such arcs the corrected fit keeps a tail of ellipses
  // much too large and the penalised one comes out too small; their errors partly cancel.
  bool penalise_partial_arcs = true;
  bool Check(std::string* why) const;
};

// Geometric fit started from `start` (the algebraic fit when absent), its bias removed as the
// options say.
std::optional<Ellipse> FitEllipseGeometric(const std::vector<Eigen::Vector2d>& points,
                                           const std::optional<Ellipse>& start = std::nullopt,
                                           const EllipseFitOptions& options = {});

}  // namespace ringcal
