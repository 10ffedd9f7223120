#include "camera/ellipse_penalised.h"

#include <ceres/ceres.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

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

// log det of the information in the regular parameters (camera/ellipse_penalised.h), from the
// points' nearest ellipse points; `signed_distances` gets their distances, negative inside.
// With psi = phi + angle, r the mean semi-axis and (e1, e2) the eccentricity vector, the ellipse
// is x(psi) = c + r (cos psi, sin psi) + (e1 cos psi + e2 sin psi, e2 cos psi - e1 sin psi):
// linear in (cx, cy, r, e1, e2), so the information stays regular at a circle.
double LogDetInformation(const double* v, const std::vector<Eigen::Vector2d>& points,
                         double* signed_distances) {
  const Ellipse e = FromParameters(v);
  const double c = std::cos(v[4]), s = std::sin(v[4]);
  const double r = 0.5 * (v[2] + v[3]), m = 0.5 * (v[2] - v[3]);
  const double e1 = m * std::cos(2 * v[4]), e2 = m * std::sin(2 * v[4]);
  Eigen::Matrix<double, 5, 5> S = Eigen::Matrix<double, 5, 5>::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    double phi = 0;
    const double d = e.Distance(points[i], &phi);
    const Eigen::Vector2d q = points[i] - e.centre;
    const double x = c * q.x() + s * q.y(), y = -s * q.x() + c * q.y();
    signed_distances[i] = std::pow(x / v[2], 2) + std::pow(y / v[3], 2) > 1 ? d : -d;
    const double cp = std::cos(phi + v[4]), sp = std::sin(phi + v[4]);
    Eigen::Matrix<double, 2, 5> g;  // d x / d (cx, cy, r, e1, e2)
    g << 1, 0, cp, cp, sp,          //
        0, 1, sp, -sp, cp;
    const Eigen::Vector2d h(-(r + e1) * sp + e2 * cp, (r - e1) * cp - e2 * sp);  // d x / d psi
    const Eigen::Matrix<double, 5, 1> b = g.transpose() * h;
    S += g.transpose() * g - b * b.transpose() / std::max(h.squaredNorm(), 1e-12);
  }
  return std::log(std::max(S.determinant(), 1e-300));
}

// Residuals: the signed distance of each point, then sqrt(K - sigma^2 log det I), so that the
// sum of squares is the penalised objective plus the constant K. K leaves a margin of 200 in
// the log-determinant (a factor e^200 in det I) above its value at the start.
struct PenalisedCost {
  const std::vector<Eigen::Vector2d>* points;
  double sigma2, offset;
  bool operator()(const double* v, double* residuals) const {
    const double q = offset - sigma2 * LogDetInformation(v, *points, residuals);
    if (!std::isfinite(q)) return false;
    residuals[points->size()] = std::sqrt(std::max(q, 0.0));  // the margin is never used up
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
