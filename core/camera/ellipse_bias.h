// The second-order bias of the geometric ellipse fit, and its removal.
//
// Least squares on a curved model is biased at order sigma^2: on a short noisy arc the fitted
// ellipse comes out too large on average, because the data fix the curvature and the semi-axes
// grow like its inverse. Box's formula (M. J. Box, "Bias in nonlinear estimation", 1971) gives
// that bias from the fit itself, b = -(sigma^2 / 2) (J^T J)^-1 J^T d with d_k = tr((J^T J)^-1 H_k),
// J the model's Jacobian over every parameter (the five of the ellipse and one per point), H_k
// the Hessian of model coordinate k and sigma^2 the residual variance. Subtracting it is the
// small-noise analogue of Kanatani's hyper-accurate correction, done in the ellipse's own
// parameters.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ringcal {

// Expected error of the geometric fit `e` = (cx, cy, a, b, angle) with point parameters `phi`
// (x_i = c + R(angle) [a cos phi_i, b sin phi_i]) on `points`, in the same five parameters.
// Directions the points do not determine (the angle of a circle) get no correction.
Eigen::Matrix<double, 5, 1> GeometricEllipseFitBias(const double* e, const std::vector<double>& phi,
                                                    const std::vector<Eigen::Vector2d>& points);

}  // namespace ringcal
