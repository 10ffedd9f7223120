// The Ceres set-up shared by the camera side's fits that give every edge point a parameter of
// its own (ellipse fit, ring pose, intrinsics): those parameters (group 0 of the ordering) are
// eliminated by the Schur complement, and the tolerances are tight because the fits are small.
#pragma once

#include <ceres/ceres.h>

namespace ringcal {

// Ceres' relative tolerances on the cost's and the parameters' change for these fits.
inline constexpr double kPointFitTolerance = 1e-12;
// Ceres' iterations at most for the ring pose and the intrinsics from the target (a cap on a fit
// that does not settle; the ellipse fit has its own in EllipseFitOptions).
inline constexpr int kPointFitIterations = 100;

// Takes ownership of `ordering`.
inline ceres::Solver::Options PointParameterSolverOptions(ceres::ParameterBlockOrdering* ordering,
                                                          int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.linear_solver_ordering.reset(ordering);
  options.max_num_iterations = max_iterations;
  options.function_tolerance = kPointFitTolerance;
  options.parameter_tolerance = kPointFitTolerance;
  return options;
}

}  // namespace ringcal
