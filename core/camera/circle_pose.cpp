#include "camera/circle_pose.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace ringcal {

namespace {

template <typename T>
void Axis(const T* angles, T* n) {
  n[0] = ceres::cos(angles[0]) * ceres::cos(angles[1]);
  n[1] = ceres::cos(angles[0]) * ceres::sin(angles[1]);
  n[2] = ceres::sin(angles[0]);
}

// An edge point against the projected circle: residual in pixels between the normalised point
// and the projection of C + r (cos(psi) e1 + sin(psi) e2), e1 and e2 spanning the circle's plane.
struct ProjectedCircleCost {
  ProjectedCircleCost(const Eigen::Vector2d& x, double radius, double fx, double fy)
      : x_(x), r_(radius), fx_(fx), fy_(fy) {}
  template <typename T>
  bool operator()(const T* c, const T* angles, const T* psi, T* res) const {
    T n[3];
    Axis(angles, n);
    // e1: the camera's x axis made orthogonal to n; e2 = n x e1.
    T e1[3] = {T(1) - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
    const T len = ceres::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (T& v : e1) v /= len;
    const T e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
                     n[0] * e1[1] - n[1] * e1[0]};
    const T cp = ceres::cos(psi[0]) * T(r_), sp = ceres::sin(psi[0]) * T(r_);
    const T X = c[0] + cp * e1[0] + sp * e2[0];
    const T Y = c[1] + cp * e1[1] + sp * e2[1];
    const T Z = c[2] + cp * e1[2] + sp * e2[2];
    res[0] = (X / Z - T(x_.x())) * T(fx_);
    res[1] = (Y / Z - T(x_.y())) * T(fy_);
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

RingPoseResult EstimateRingPose(const std::vector<Eigen::Vector2d>& outer,
                                const std::vector<Eigen::Vector2d>& inner,
                                const Eigen::Matrix3d& outer_conic,
                                const Eigen::Matrix3d& inner_conic, double outer_radius,
                                double inner_radius, double fx, double fy, bool refine_with_inner) {
  RingPoseResult result;
  const auto po = CirclePosesFromConic(outer_conic, outer_radius);
  const auto pi = CirclePosesFromConic(inner_conic, inner_radius);
  if (po.empty() || pi.empty()) {
    result.why = "the ellipses are not the image of a circle in front of the camera";
    return result;
  }
  // The true plane is the one both circles agree on: smallest normal angle plus centre distance.
  double best = INFINITY;
  for (const CirclePose& a : po)
    for (const CirclePose& b : pi) {
      const double cost = std::acos(std::clamp(a.normal.dot(b.normal), -1.0, 1.0)) +
                          (a.centre - b.centre).norm() / outer_radius;
      if (cost < best) best = cost, result.closed_form = a;
    }

  double c[3] = {result.closed_form.centre.x(), result.closed_form.centre.y(),
                 result.closed_form.centre.z()};
  const Eigen::Vector3d n0 = result.closed_form.normal;
  double angles[2] = {std::asin(std::clamp(n0.z(), -1.0, 1.0)), std::atan2(n0.y(), n0.x())};
  ceres::Problem problem;
  auto* ordering = new ceres::ParameterBlockOrdering;
  std::vector<double> psi(outer.size() + (refine_with_inner ? inner.size() : 0));
  // Start each point's angle at its direction from the centre in the circle's plane.
  const Eigen::Vector3d e1 = (Eigen::Vector3d::UnitX() - n0.x() * n0).normalized(),
                        e2 = n0.cross(e1);
  size_t k = 0;
  for (int ring = 0; ring < (refine_with_inner ? 2 : 1); ++ring) {
    const auto& pts = ring == 0 ? outer : inner;
    const double r = ring == 0 ? outer_radius : inner_radius;
    for (const Eigen::Vector2d& x : pts) {
      // The ray through x meets the closed-form plane at X.
      const Eigen::Vector3d ray(x.x(), x.y(), 1.0);
      const Eigen::Vector3d X = ray * (n0.dot(result.closed_form.centre) / n0.dot(ray));
      const Eigen::Vector3d d = X - result.closed_form.centre;
      psi[k] = std::atan2(d.dot(e2), d.dot(e1));
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ProjectedCircleCost, 2, 3, 2, 1>(
                                   new ProjectedCircleCost(x, r, fx, fy)),
                               new ceres::HuberLoss(1.5), c, angles, &psi[k]);
      ordering->AddElementToGroup(&psi[k], 0);
      ++k;
    }
  }
  ordering->AddElementToGroup(c, 1);
  ordering->AddElementToGroup(angles, 1);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.linear_solver_ordering.reset(ordering);
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    result.why = "the ring pose refinement failed: " + summary.message;
    return result;
  }
  double n[3];
  Axis(angles, n);
  result.refined.centre = Eigen::Vector3d(c[0], c[1], c[2]);
  result.refined.normal = Eigen::Vector3d(n[0], n[1], n[2]);
  if (result.refined.normal.dot(result.refined.centre) > 0) result.refined.normal *= -1;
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
    const double scale = 2.0 * summary.final_cost / dof;  // the edge noise, estimated
    Eigen::Matrix<double, 3, 2> J;
    J << -std::sin(angles[0]) * std::cos(angles[1]), -std::cos(angles[0]) * std::sin(angles[1]),
        -std::sin(angles[0]) * std::sin(angles[1]), std::cos(angles[0]) * std::cos(angles[1]),
        std::cos(angles[0]), 0.0;
    result.centre_covariance = scale * cc;
    result.normal_covariance = scale * J * ca * J.transpose();
  }
  result.ok = true;
  return result;
}

}  // namespace ringcal
