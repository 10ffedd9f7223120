#include "camera/circle_pose.h"
#include "camera/edge_correlation.h"

#include "camera/circle_model.h"
#include "camera/point_parameter_solver.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace ringcal {

namespace {

// An edge point against the projected circle: residual in pixels between the normalised point
// and the projection of the circle's point at psi.
struct ProjectedCircleCost {
  ProjectedCircleCost(const Eigen::Vector2d& x, double radius, double fx, double fy)
      : x_(x), r_(radius), fx_(fx), fy_(fy) {}
  template <typename T>
  bool operator()(const T* c, const T* angles, const T* psi, T* res) const {
    T X[3];
    circle_model::Point(c, angles, r_, psi[0], X);
    res[0] = (X[0] / X[2] - T(x_.x())) * T(fx_);
    res[1] = (X[1] / X[2] - T(x_.y())) * T(fy_);
    return true;
  }
  Eigen::Vector2d x_;
  double r_, fx_, fy_;
};

// The circle cut from the cone x^T C x = 0 by the plane with normal n at unit distance, scaled so
// that its radius is `radius`.
bool CircleOnPlane(const Eigen::Matrix3d& C, const Eigen::Vector3d& n, double radius,
                   CirclePose* out) {
  Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  Eigen::Matrix3d B;
  B << e1, e2, n;
  const Eigen::Matrix3d M = B.transpose() * C * B;
  const Eigen::Matrix2d A = M.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = M.topRightCorner<2, 1>();
  const double lambda = 0.5 * A.trace();
  if (std::abs(A.determinant()) < 1e-18) return false;
  const Eigen::Vector2d m = -A.inverse() * b;
  const double rho2 = (b.dot(A.inverse() * b) - M(2, 2)) / lambda;
  if (!(rho2 > 0)) return false;
  Eigen::Vector3d centre = (n + m.x() * e1 + m.y() * e2) * (radius / std::sqrt(rho2));
  if (centre.z() < 0) centre = -centre;
  Eigen::Vector3d normal = n;
  if (normal.dot(centre) > 0) normal = -normal;
  out->centre = centre;
  out->normal = normal;
  return true;
}

}  // namespace

std::vector<CirclePose> CirclePosesFromConic(const Eigen::Matrix3d& conic, double radius) {
  Eigen::Matrix3d C = 0.5 * (conic + conic.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  Eigen::Vector3d l = eig.eigenvalues();  // ascending
  // Signature (-, +, +) wanted: two positive eigenvalues and one negative.
  if (l(1) < 0) {
    C = -C;
    eig.compute(C);
    l = eig.eigenvalues();
  }
  if (!(l(0) < 0 && l(1) > 0)) return {};
  const double l3 = l(0), l2 = l(1), l1 = l(2);
  const Eigen::Vector3d v3 = eig.eigenvectors().col(0), v1 = eig.eigenvectors().col(2);
  const double a = std::sqrt((l1 - l2) / (l1 - l3)), c = std::sqrt((l2 - l3) / (l1 - l3));
  std::vector<CirclePose> poses;
  for (double sign : {1.0, -1.0}) {
    CirclePose p;
    if (CircleOnPlane(C, (sign * a * v1 + c * v3).normalized(), radius, &p)) poses.push_back(p);
  }
  return poses;
}

std::optional<CirclePose> ClosedFormRingPose(const Eigen::Matrix3d& outer_conic,
                                             const Eigen::Matrix3d& inner_conic,
                                             double outer_radius, double inner_radius) {
  const auto po = CirclePosesFromConic(outer_conic, outer_radius);
  const auto pi = CirclePosesFromConic(inner_conic, inner_radius);
  if (po.empty() || pi.empty()) return std::nullopt;
  // The true plane is the one both circles agree on: smallest normal angle plus centre distance.
  double best = INFINITY;
  CirclePose chosen;
  for (const CirclePose& a : po)
    for (const CirclePose& b : pi) {
      const double cost = std::acos(std::clamp(a.normal.dot(b.normal), -1.0, 1.0)) +
                          (a.centre - b.centre).norm() / outer_radius;
      if (cost < best) best = cost, chosen = a;
    }
  return chosen;
}

void NormalToAngles(const Eigen::Vector3d& n, double* angles) {
  angles[0] = std::asin(std::clamp(n.z(), -1.0, 1.0));
  angles[1] = std::atan2(n.y(), n.x());
}

double CircleAngleOfRay(const CirclePose& pose, const Eigen::Vector2d& x) {
  const Eigen::Vector3d& n = pose.normal;
  const Eigen::Vector3d e1 = (Eigen::Vector3d::UnitX() - n.x() * n).normalized(), e2 = n.cross(e1);
  // The ray through x meets the circle's plane at X.
  const Eigen::Vector3d ray(x.x(), x.y(), 1.0);
  const Eigen::Vector3d d = ray * (n.dot(pose.centre) / n.dot(ray)) - pose.centre;
  return std::atan2(d.dot(e2), d.dot(e1));
}

namespace {

// How much the edge points' correlation along the contours inflates the covariance
// (camera/edge_correlation.h); both rings' points are signed away from the outer conic's centre.
double EdgeInflation(ceres::Problem& problem, const std::vector<Eigen::Vector2d>& outer,
                     const std::vector<Eigen::Vector2d>& inner, const Eigen::Matrix3d& outer_conic,
                     bool with_inner) {
  ceres::Problem::EvaluateOptions options;
  options.apply_loss_function = false;
  std::vector<double> residuals;
  if (!problem.Evaluate(options, nullptr, &residuals, nullptr, nullptr)) return 1.0;
  const Eigen::Matrix2d A = outer_conic.topLeftCorner<2, 2>();
  if (std::abs(A.determinant()) < 1e-300) return 1.0;
  const Eigen::Vector2d centre = -A.inverse() * outer_conic.topRightCorner<2, 1>();
  std::vector<EdgeContour> contours = {{&outer, centre}};
  if (with_inner) contours.push_back({&inner, centre});
  return ContourResidualInflation(residuals, contours);
}

}  // namespace

RingPoseResult EstimateRingPose(const std::vector<Eigen::Vector2d>& outer,
                                const std::vector<Eigen::Vector2d>& inner,
                                const Eigen::Matrix3d& outer_conic,
                                const Eigen::Matrix3d& inner_conic, double outer_radius,
                                double inner_radius, double fx, double fy, bool refine_with_inner) {
  RingPoseResult result;
  const auto closed = ClosedFormRingPose(outer_conic, inner_conic, outer_radius, inner_radius);
  if (!closed) {
    result.Refuse(ReasonCode::kPoorFit,
                  "the ellipses are not the image of a circle in front of the camera");
    return result;
  }
  result.closed_form = *closed;

  double c[3] = {result.closed_form.centre.x(), result.closed_form.centre.y(),
                 result.closed_form.centre.z()};
  const Eigen::Vector3d n0 = result.closed_form.normal;
  double angles[2];
  NormalToAngles(n0, angles);
  ceres::Problem problem;
  auto* ordering = new ceres::ParameterBlockOrdering;
  std::vector<double> psi(outer.size() + (refine_with_inner ? inner.size() : 0));
  size_t k = 0;
  for (int ring = 0; ring < (refine_with_inner ? 2 : 1); ++ring) {
    const auto& pts = ring == 0 ? outer : inner;
    const double r = ring == 0 ? outer_radius : inner_radius;
    for (const Eigen::Vector2d& x : pts) {
      psi[k] = CircleAngleOfRay(result.closed_form, x);
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ProjectedCircleCost, 2, 3, 2, 1>(
                                   new ProjectedCircleCost(x, r, fx, fy)),
                               new ceres::HuberLoss(circle_model::kEdgeHuberPx), c, angles,
                               &psi[k]);
      ordering->AddElementToGroup(&psi[k], 0);
      ++k;
    }
  }
  ordering->AddElementToGroup(c, 1);
  ordering->AddElementToGroup(angles, 1);
  const ceres::Solver::Options options = PointParameterSolverOptions(ordering, kPointFitIterations);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    result.Refuse(ReasonCode::kNotConverged, "the ring pose refinement failed: " + summary.message);
    return result;
  }
  double n[3];
  circle_model::Axis(angles, n);
  result.refined.centre = Eigen::Vector3d(c[0], c[1], c[2]);
  result.refined.normal = Eigen::Vector3d(n[0], n[1], n[2]);
  if (result.refined.normal.dot(result.refined.centre) > 0) result.refined.normal *= -1;
  std::vector<double> rho;
  rho.reserve(inner.size());
  for (const Eigen::Vector2d& x : inner) {
    const Eigen::Vector3d ray(x.x(), x.y(), 1.0);
    const double along = ray.dot(result.refined.normal);
    if (std::abs(along) < 1e-12) continue;
    const double t = result.refined.normal.dot(result.refined.centre) / along;
    rho.push_back((t * ray - result.refined.centre).norm());
  }
  if (!rho.empty()) {
    auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    result.inner_radius_measured = median(rho);
    for (double& r : rho) r = std::abs(r - result.inner_radius_measured);
    // The median's standard error from the median absolute deviation (Gaussian spread).
    result.inner_radius_sigma =
        1.2533 * 1.4826 * median(rho) / std::sqrt(static_cast<double>(rho.size()));
  }
  const int dof = std::max(1, summary.num_residuals - static_cast<int>(psi.size()) - 5);
  result.rms_px = std::sqrt(2.0 * summary.final_cost / std::max(1, summary.num_residuals));

  ceres::Covariance::Options cov_options;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{c, c}, {angles, angles}};
  if (covariance.Compute(blocks, &problem)) {
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> cc;
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> ca;
    covariance.GetCovarianceBlock(c, c, cc.data());
    covariance.GetCovarianceBlock(angles, angles, ca.data());
    // The edge noise, estimated, and the edge points' correlation along each contour.
    const double scale = 2.0 * summary.final_cost / dof *
                         EdgeInflation(problem, outer, inner, outer_conic, refine_with_inner);
    Eigen::Matrix<double, 3, 2> J;
    J << -std::sin(angles[0]) * std::cos(angles[1]), -std::cos(angles[0]) * std::sin(angles[1]),
        -std::sin(angles[0]) * std::sin(angles[1]), std::cos(angles[0]) * std::cos(angles[1]),
        std::cos(angles[0]), 0.0;
    result.centre_covariance = scale * cc;
    result.normal_covariance = scale * J * ca * J.transpose();
  }
  result.usable = true;
  result.code = ReasonCode::kOk;
  return result;
}

}  // namespace ringcal
