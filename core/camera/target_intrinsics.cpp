#include "camera/target_intrinsics.h"
#include "camera/edge_correlation.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "camera/circle_model.h"
#include "camera/circle_pose.h"
#include "camera/point_parameter_solver.h"

namespace ringcal {

namespace {

// The fewest ring views the intrinsics are estimated from: three circles' images fix the focal
// lengths and the principal point (each view gives two constraints on the image of the absolute
// conic).
constexpr size_t kMinRingViews = 3;
// The circle centre's eigenvalue is real when its imaginary part is below this share of its size
// (the round-off of a 3 x 3 eigen-decomposition).
constexpr double kRealEigenvalueShare = 1e-9;
// px: the conditioning's scale when the image's width is not known: a VGA-to-HD image's size.
constexpr double kDefaultConditioningScalePx = 1000.0;

// The point p + t q of the line l (p, q spanning it) on the conic C: complex t when l misses C.
std::optional<Eigen::Vector3cd> LineMeetsConic(const Eigen::Vector3d& l, const Eigen::Matrix3d& C) {
  const Eigen::Vector3d p = l.unitOrthogonal(), q = l.cross(p).normalized();
  const double a = q.dot(C * q), b = p.dot(C * q), c = p.dot(C * p);
  const double disc = a * c - b * b;  // > 0: no real meeting point
  if (!(disc > 0) || a == 0) return std::nullopt;
  const std::complex<double> t(-b / a, std::sqrt(disc) / std::abs(a));
  return p.cast<std::complex<double>>() + t * q.cast<std::complex<double>>();
}

// Unknowns of w = [w1 0 w3; 0 w2 w4; w3 w4 w5] under each model, and the coefficients of
// I^T w I in them.
struct ModelLayout {
  bool one_focal, pp_fixed;
  int Unknowns() const { return (one_focal ? 1 : 2) + (pp_fixed ? 0 : 2) + 1; }
  Eigen::VectorXcd Row(const Eigen::Vector3cd& I) const {
    Eigen::VectorXcd r(Unknowns());
    int k = 0;
    if (one_focal) {
      r(k++) = I(0) * I(0) + I(1) * I(1);
    } else {
      r(k++) = I(0) * I(0);
      r(k++) = I(1) * I(1);
    }
    if (!pp_fixed) {
      r(k++) = 2.0 * I(0) * I(2);
      r(k++) = 2.0 * I(1) * I(2);
    }
    r(k++) = I(2) * I(2);
    return r;
  }
  // (w1, w2, w3, w4, w5) from the solved unknowns.
  Eigen::Matrix<double, 5, 1> Expand(const Eigen::VectorXd& x) const {
    Eigen::Matrix<double, 5, 1> w = Eigen::Matrix<double, 5, 1>::Zero();
    int k = 0;
    w(0) = x(k++);
    w(1) = one_focal ? w(0) : x(k++);
    if (!pp_fixed) {
      w(2) = x(k++);
      w(3) = x(k++);
    }
    w(4) = x(k++);
    return w;
  }
};

// Pixel coordinates u = s x + u0: the linear solve runs in x, where the numbers are near 1.
struct Conditioning {
  double s = 1;
  Eigen::Vector2d u0 = Eigen::Vector2d::Zero();
  Eigen::Matrix3d H() const {
    Eigen::Matrix3d h;
    h << s, 0, u0.x(), 0, s, u0.y(), 0, 0, 1;
    return h;
  }
};

std::optional<Intrinsics> SolveLinear(const std::vector<Eigen::Vector3cd>& points,
                                      const ModelLayout& layout, const Conditioning& cond,
                                      std::string* why) {
  const int n = layout.Unknowns();
  Eigen::MatrixXd A(2 * points.size(), n);
  for (size_t i = 0; i < points.size(); ++i) {
    // One complex equation, scaled to unit norm as a whole: its real or imaginary part alone can
    // vanish (then it carries no equation, and normalising it would blow up rounding noise).
    const Eigen::VectorXcd r = layout.Row(points[i]).normalized();
    A.row(2 * i) = r.real().transpose();
    A.row(2 * i + 1) = r.imag().transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  Eigen::VectorXd x = svd.matrixV().col(n - 1);
  Eigen::Matrix<double, 5, 1> w = layout.Expand(x);
  if (w(0) < 0) w = -w;
  const double c = -w(2) / w(0), d = -w(3) / w(1);
  const double lambda = w(4) - c * c * w(0) - d * d * w(1);
  if (!(w(0) > 0 && w(1) > 0 && lambda > 0)) {
    *why =
        "the image of the absolute conic came out not positive definite: the views are too "
        "alike (all facing the camera) or the ellipses too noisy";
    return std::nullopt;
  }
  Intrinsics k;
  k.fx = cond.s * std::sqrt(lambda / w(0));
  k.fy = cond.s * std::sqrt(lambda / w(1));
  k.cx = cond.u0.x() + cond.s * c;
  k.cy = cond.u0.y() + cond.s * d;
  return k;
}

struct ViewState {
  double c[3];
  double angles[2];
  std::vector<double> psi;
};

// How much the edge points' correlation along each contour inflates the covariance (see
// camera/edge_correlation.h): the residuals in the order the blocks were added (view, outer then
// inner ring, edge by edge), signed along the direction away from the ring's centre.
double EdgeInflation(ceres::Problem& problem, const std::vector<const RingView*>& views) {
  ceres::Problem::EvaluateOptions options;
  options.apply_loss_function = false;
  std::vector<double> residuals;
  if (!problem.Evaluate(options, nullptr, &residuals, nullptr, nullptr)) return 1.0;
  std::vector<EdgeContour> contours;
  for (const RingView* view : views)
    for (const auto* pts : {&view->outer_edges, &view->inner_edges})
      contours.push_back({pts, view->outer.centre});
  return ContourResidualInflation(residuals, contours);
}

// Refines `k` over every view; false (with why) when the solver gives up.
bool Refine(const std::vector<const RingView*>& views, const TargetIntrinsicsOptions& o,
            Intrinsics* k, Eigen::Matrix4d* k_covariance, double* rms, std::string* why) {
  const bool one_focal = o.model == IntrinsicsSource::kOneFocal;
  double kp[4] = {k->fx, one_focal ? k->fx : k->fy, k->cx, k->cy};
  std::vector<ViewState> states(views.size());
  ceres::Problem problem;
  auto* ordering = new ceres::ParameterBlockOrdering;
  const Eigen::Matrix3d K = k->K();  // the linear solution every view starts from
  for (size_t v = 0; v < views.size(); ++v) {
    const RingView& view = *views[v];
    const auto pose =
        ClosedFormRingPose(NormalisedConic(view.outer.Conic(), K),
                           NormalisedConic(view.inner.Conic(), K), o.outer_radius, o.inner_radius);
    if (!pose) {
      *why =
          "view " + view.id + ": its ellipses are not the image of a circle with these intrinsics";
      return false;
    }
    ViewState& s = states[v];
    for (int i = 0; i < 3; ++i) s.c[i] = pose->centre(i);
    NormalToAngles(pose->normal, s.angles);
    s.psi.resize(view.outer_edges.size() + view.inner_edges.size());
    size_t j = 0;
    for (int ring = 0; ring < 2; ++ring) {
      const auto& pts = ring == 0 ? view.outer_edges : view.inner_edges;
      const double r = ring == 0 ? o.outer_radius : o.inner_radius;
      for (const Eigen::Vector2d& u : pts) {
        const Eigen::Vector2d x((u.x() - k->cx) / k->fx, (u.y() - k->cy) / k->fy);
        s.psi[j] = CircleAngleOfRay(*pose, x);
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<circle_model::EdgeWithIntrinsicsCost, 2, 4, 3, 2, 1>(
                new circle_model::EdgeWithIntrinsicsCost(u, r, one_focal)),
            new ceres::HuberLoss(circle_model::kEdgeHuberPx), kp, s.c, s.angles, &s.psi[j]);
        ordering->AddElementToGroup(&s.psi[j], 0);
        ++j;
      }
    }
    ordering->AddElementToGroup(s.c, 1);
    ordering->AddElementToGroup(s.angles, 1);
  }
  ordering->AddElementToGroup(kp, 1);
  std::vector<int> held;
  if (one_focal) held.push_back(1);
  if (o.principal_point) held.insert(held.end(), {2, 3});
  if (!held.empty()) problem.SetManifold(kp, new ceres::SubsetManifold(4, held));

  const ceres::Solver::Options options = PointParameterSolverOptions(ordering, kPointFitIterations);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable() || !(kp[0] > 0) || !((one_focal ? kp[0] : kp[1]) > 0)) {
    *why = "the intrinsics refinement did not converge: " + summary.message;
    return false;
  }
  k->fx = kp[0];
  k->fy = one_focal ? kp[0] : kp[1];
  k->cx = kp[2];
  k->cy = kp[3];
  // Each edge point's residual is a 2-vector: the RMS of its length, the distance to the curve.
  *rms = std::sqrt(4.0 * summary.final_cost / std::max(1, summary.num_residuals));

  ceres::Covariance::Options cov_options;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{kp, kp}};
  if (covariance.Compute(blocks, &problem)) {
    Eigen::Matrix<double, 4, 4, Eigen::RowMajor> cov;
    covariance.GetCovarianceBlock(kp, kp, cov.data());
    const int dof = std::max(1, summary.num_residuals - summary.num_effective_parameters);
    const double scale = 2.0 * summary.final_cost / dof;
    *k_covariance = scale * EdgeInflation(problem, views) * cov;
    if (one_focal) {  // fy is fx
      k_covariance->row(1) = k_covariance->row(0);
      k_covariance->col(1) = k_covariance->col(0);
    }
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector3cd> ImagedCircularPoints(const Eigen::Matrix3d& outer,
                                                   const Eigen::Matrix3d& inner) {
  if (std::abs(outer.determinant()) < 1e-300) return {};
  Eigen::EigenSolver<Eigen::Matrix3d> eig(outer.inverse() * inner);
  const Eigen::Vector3cd values = eig.eigenvalues();
  // The imaged centre belongs to the eigenvalue that stands apart; the other two are equal in
  // theory (the vanishing line counted twice).
  int apart = 0;
  double best_gap = -1;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::min(std::abs(values(i) - values((i + 1) % 3)),
                                std::abs(values(i) - values((i + 2) % 3)));
    if (gap > best_gap) best_gap = gap, apart = i;
  }
  if (std::abs(values(apart).imag()) > kRealEigenvalueShare * std::abs(values(apart))) return {};
  const Eigen::Vector3d centre = eig.eigenvectors().col(apart).real();
  const Eigen::Vector3d line = outer * centre;
  std::vector<Eigen::Vector3cd> points;
  for (const Eigen::Matrix3d* C : {&outer, &inner})
    if (auto I = LineMeetsConic(line, *C)) points.push_back(*I);
  if (points.size() < 2) return {};
  return points;
}

TargetIntrinsicsResult EstimateIntrinsicsFromRings(const std::vector<RingView>& views,
                                                   const TargetIntrinsicsOptions& o) {
  TargetIntrinsicsResult result;
  if (o.model != IntrinsicsSource::kOneFocal && o.model != IntrinsicsSource::kTwoFocal) {
    result.Refuse(ReasonCode::kUnsupported,
                  "intrinsics from the target need the one-focal or two-focal model");
    return result;
  }
  Conditioning cond;
  if (o.principal_point) {
    cond.u0 = *o.principal_point;
  } else if (o.image_width > 0 && o.image_height > 0) {
    cond.u0 = Eigen::Vector2d(o.image_width - 1, o.image_height - 1) / 2;
  } else {
    for (const RingView& v : views) cond.u0 += v.outer.centre / views.size();
  }
  cond.s = o.image_width > 0 ? o.image_width : kDefaultConditioningScalePx;
  const Eigen::Matrix3d H = cond.H();

  std::vector<Eigen::Vector3cd> points;
  std::vector<const RingView*> used;
  for (const RingView& v : views) {
    const auto I = ImagedCircularPoints(NormalisedConic(v.outer.Conic(), H),
                                        NormalisedConic(v.inner.Conic(), H));
    if (I.empty()) {
      result.warnings.push_back("view " + v.id +
                                ": no imaged circular points (seen too nearly head on), left out");
      continue;
    }
    points.insert(points.end(), I.begin(), I.end());
    used.push_back(&v);
    result.views_used.push_back(v.id);
  }
  if (used.size() < kMinRingViews) {
    result.Refuse(ReasonCode::kTooFewPoses,
                  "intrinsics from the target need " + std::to_string(kMinRingViews) +
                      " views of the ring or more, " + std::to_string(used.size()) + " usable");
    return result;
  }
  const ModelLayout layout{o.model == IntrinsicsSource::kOneFocal, o.principal_point.has_value()};
  auto linear = SolveLinear(points, layout, cond, &result.verdict);
  if (!linear) {
    result.code = ReasonCode::kDegenerate;
    return result;
  }
  linear->image_width = o.image_width;
  linear->image_height = o.image_height;
  result.linear = *linear;
  result.intrinsics = *linear;
  if (o.refine &&
      !Refine(used, o, &result.intrinsics, &result.covariance, &result.rms_px, &result.verdict)) {
    result.code = ReasonCode::kNotConverged;
    return result;
  }
  for (int i = 0; i < 4; ++i) result.sigma(i) = std::sqrt(std::max(0.0, result.covariance(i, i)));
  result.usable = true;
  result.code = ReasonCode::kOk;
  return result;
}

}  // namespace ringcal
