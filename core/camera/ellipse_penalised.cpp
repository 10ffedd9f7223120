#include "camera/ellipse_penalised.h"

#include <ceres/ceres.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "camera/ellipse_bias.h"

namespace ringcal {

namespace {

Ellipse FromParameters(const double* v) {
  Ellipse e;
  e.centre = {v[0], v[1]};
  e.a = v[2];
  e.b = v[3];
  e.angle = v[4];
  return e;
}

// log det of the information in the regular parameters (camera/ellipse_penalised.h), with the
// points' nearest-point parameters; `signed_distances` gets their distances, negative inside.
double LogDetInformation(const double* v, const std::vector<Eigen::Vector2d>& points,
                         double* signed_distances) {
  const Ellipse e = FromParameters(v);
  const double c = std::cos(v[4]), s = std::sin(v[4]);
  std::vector<double> phi(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double d = e.Distance(points[i], &phi[i]);
    const Eigen::Vector2d q = points[i] - e.centre;
    const double x = c * q.x() + s * q.y(), y = -s * q.x() + c * q.y();
    signed_distances[i] = std::pow(x / v[2], 2) + std::pow(y / v[3], 2) > 1 ? d : -d;
  }
  const double det = GeometricEllipseFitInformation(v, phi).determinant();
  return std::log(std::max(det, 1e-300)) -
         2 * std::log(std::max(std::abs(std::abs(v[2]) - std::abs(v[3])), 1e-12));
}

// Residuals: the signed distance of each point, then sqrt(K - sigma^2 log det I), so that the
// sum of squares is the penalised objective plus the constant K. K leaves a margin of 200 in
// the log-determinant (a factor e^200 in det I) above its value at the start.
struct PenalisedCost {
  const std::vector<Eigen::Vector2d>* points;
  double sigma2, offset;
  bool operator()(const double* v, double* residuals) const {
    const double q = offset - sigma2 * LogDetInformation(v, *points, residuals);
    if (!(q >= 0)) return false;
    residuals[points->size()] = std::sqrt(q);
    return true;
  }
};

}  // namespace

std::optional<Ellipse> FitEllipsePenalised(const std::vector<Eigen::Vector2d>& points,
                                           const Ellipse& start, double sigma2, double max_axis,
                                           int max_iterations) {
  if (points.size() < 6 || !(sigma2 >= 0)) return std::nullopt;
  double v[5] = {start.centre.x(), start.centre.y(), start.a, start.b, start.angle};
  std::vector<double> scratch(points.size());
  const double offset = sigma2 * (LogDetInformation(v, points, scratch.data()) + 200);
  auto* cost = new ceres::NumericDiffCostFunction<PenalisedCost, ceres::CENTRAL, ceres::DYNAMIC, 5>(
      new PenalisedCost{&points, sigma2, offset}, ceres::TAKE_OWNERSHIP,
      static_cast<int>(points.size()) + 1);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, v);
  const double lo = 1e-3;
  for (int i : {2, 3}) {
    v[i] = std::max(v[i], lo);
    problem.SetParameterLowerBound(v, i, lo);
    if (max_axis > 0) {
      v[i] = std::min(v[i], max_axis);
      problem.SetParameterUpperBound(v, i, max_axis);
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(v[0] + v[1] + v[2] + v[3] + v[4]))
    return std::nullopt;
  Ellipse out = FromParameters(v);
  if (out.b > out.a) {
    std::swap(out.a, out.b);
    out.angle += M_PI / 2;
  }
  out.angle = std::remainder(out.angle, M_PI);
  return out;
}

}  // namespace ringcal
