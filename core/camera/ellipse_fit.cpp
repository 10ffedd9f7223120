#include "camera/ellipse_fit.h"

#include "camera/point_parameter_solver.h"
#include "common/option_check.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ringcal {

bool EllipseFitOptions::Check(std::string* why) const {
  return OptionAtLeast(why, "max_iterations", max_iterations, 1) &&
         OptionAtLeast(why, "huber_px", huber_px, 0) &&
         OptionAtLeast(why, "max_axis_per_extent", max_axis_per_extent, 0);
}

namespace {

// p - x(phi), x(phi) = c + R(theta) [a cos(phi), b sin(phi)]: the orthogonal-distance residual.
struct EllipsePointCost {
  explicit EllipsePointCost(const Eigen::Vector2d& p) : p_(p) {}
  template <typename T>
  bool operator()(const T* e, const T* phi, T* r) const {
    const T c = ceres::cos(e[4]), s = ceres::sin(e[4]);
    const T x = e[2] * ceres::cos(phi[0]), y = e[3] * ceres::sin(phi[0]);
    r[0] = T(p_.x()) - (e[0] + c * x - s * y);
    r[1] = T(p_.y()) - (e[1] + s * x + c * y);
    return true;
  }
  Eigen::Vector2d p_;
};

Ellipse Canonical(double cx, double cy, double a, double b, double angle) {
  Ellipse e;
  e.centre = {cx, cy};
  a = std::abs(a);
  b = std::abs(b);
  if (b > a) {
    std::swap(a, b);
    angle += M_PI / 2;
  }
  e.a = a;
  e.b = b;
  e.angle = std::remainder(angle, M_PI);
  return e;
}

double Rms(const Ellipse& e, const std::vector<Eigen::Vector2d>& points) {
  double sum = 0;
  for (const auto& p : points) sum += std::pow(e.Distance(p), 2);
  return points.empty() ? 0 : std::sqrt(sum / static_cast<double>(points.size()));
}

}  // namespace

std::optional<Ellipse> FitEllipseAlgebraic(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 5) return std::nullopt;
  std::vector<cv::Point2f> pts;
  pts.reserve(points.size());
  for (const auto& p : points)
    pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  cv::RotatedRect r;
  try {
    r = cv::fitEllipseDirect(pts);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (!(r.size.width > 0 && r.size.height > 0) || !std::isfinite(r.center.x)) return std::nullopt;
  Ellipse e = Canonical(r.center.x, r.center.y, r.size.width / 2.0, r.size.height / 2.0,
                        r.angle * M_PI / 180.0);
  e.rms = Rms(e, points);
  return e;
}

std::optional<Ellipse> FitEllipseGeometric(const std::vector<Eigen::Vector2d>& points,
                                           const std::optional<Ellipse>& start,
                                           const EllipseFitOptions& o) {
  std::optional<Ellipse> init = start ? start : FitEllipseAlgebraic(points);
  if (!init || points.size() < 5) return std::nullopt;
  double e[5] = {init->centre.x(), init->centre.y(), init->a, init->b, init->angle};
  std::vector<double> phi(points.size());
  ceres::Problem problem;
  auto* ordering = new ceres::ParameterBlockOrdering;
  for (size_t i = 0; i < points.size(); ++i) {
    init->Distance(points[i], &phi[i]);
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<EllipsePointCost, 2, 5, 1>(new EllipsePointCost(points[i])),
        o.huber_px > 0 ? new ceres::HuberLoss(o.huber_px) : nullptr, e, &phi[i]);
    ordering->AddElementToGroup(&phi[i], 0);
  }
  ordering->AddElementToGroup(e, 1);
  double L = 0;
  if (o.max_axis_per_extent > 0) {
    // On a short noisy arc the likelihood can keep falling toward ever larger ellipses; the
    // semi-axes are held to what points covering a third of the ellipse allow.
    Eigen::Vector2d lo = points[0], hi = points[0];
    for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    L = o.max_axis_per_extent * (hi - lo).norm();
    for (int i : {2, 3}) {
      e[i] = std::clamp(e[i], -L, L);
      problem.SetParameterLowerBound(e, i, -L);
      problem.SetParameterUpperBound(e, i, L);
    }
  }
  const ceres::Solver::Options options = PointParameterSolverOptions(ordering, o.max_iterations);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable() || !(std::abs(e[2]) > 0 && std::abs(e[3]) > 0))
    return std::nullopt;
  Ellipse out = Canonical(e[0], e[1], e[2], e[3], e[4]);
  out.rms = Rms(out, points);
  return out;
}

}  // namespace ringcal
