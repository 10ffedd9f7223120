// The Jeffreys-penalised geometric ellipse fit, for arcs around half an ellipse.
//
// On such an arc the geometric fit's errors have a long tail of ellipses far too large: points
// that happen to look flatter than they are. Box's correction (camera/ellipse_bias.h) is a local
// expansion about the fit and does not reach that tail. Firth's penalised likelihood (D. Firth,
// "Bias reduction of maximum likelihood estimates", Biometrika 80, 1993) does: it maximises the
// log-likelihood plus half the log-determinant of the Fisher information (Jeffreys' prior),
// which removes the first-order bias and pulls in the fits the points hardly constrain. For
// Gaussian edge noise of variance sigma^2 that is
//   minimise  sum_i d_i^2 - sigma^2 log det I,
// d_i the orthogonal distances and I the information the points carry about the ellipse, their
// own parameters profiled out (per unit variance). I is taken in parameters that stay regular at
// a circle: centre, mean semi-axis and the eccentricity vector (a - b) / 2 (cos 2 angle,
// sin 2 angle), in which the ellipse is linear. sigma^2 comes from the unpenalised fit.
// On its own it comes out too small on short arcs (a third of the ellipse), where the prior
// outweighs what the points say, and gains nothing over Box's correction on near-complete ones.
// The geometric fit (camera/ellipse_fit.h) takes the ellipse halfway between the two on arcs
// under 270 deg: their errors there have opposite signs and partly cancel.
#pragma once

#include <optional>
#include <vector>

#include "camera/ellipse.h"

namespace ringcal {

// The penalised fit of `points`, started from their unpenalised geometric fit `start`, whose
// residual variance is `sigma2` (px^2; 0 gives the geometric fit). Semi-axes at most
// `max_axis` px (0: unbounded).
std::optional<Ellipse> FitEllipsePenalised(const std::vector<Eigen::Vector2d>& points,
                                           const Ellipse& start, double sigma2, double max_axis,
                                           int max_iterations);

}  // namespace ringcal
