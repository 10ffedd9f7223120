// The Ceres set-up shared by the camera side's fits that give every edge point a parameter of
// its own (ellipse fit, ring pose, intrinsics): those parameters (group 0 of the ordering) are
// eliminated by the Schur complement, and the tolerances are tight because the fits are small.
#pragma once

#include <ceres/ceres.h>

namespace ringcal {

// Takes ownership of `ordering`.
inline ceres::Solver::Options PointParameterSolverOptions(ceres::ParameterBlockOrdering* ordering,
                                                          int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.linear_solver_ordering.reset(ordering);
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  return options;
}

}  // namespace ringcal
