#include "lidar/circle_fit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>

#include "lidar/circle_cost.h"

namespace ringcal::lidar {

bool CircleFitOptions::Check(std::string* why) const {
  if (radius > 0 && border_sigma > 0 && plane_sigma > 0 && robust_scale > 0 && max_iterations > 0 &&
      max_spot_shrink >= 0 && max_spot_shrink < radius)
    return true;
  if (why)
    *why =
        "the circle fit needs a positive radius, sigmas, robust scale and iterations, and a spot's "
        "shrink of 0 up to less than the radius";
  return false;
}

namespace {

// Ceres' relative tolerances on the cost's and the parameters' change for a pose's circle fit.
constexpr double kFitTolerance = 1e-10;

// m: a board point counts as inside a candidate hole when this far inside its edge; a board
// beam's position in the plane moves by its range noise times the tangent of the incidence
// (2 cm x tan 35 deg = 1.4 cm), so nearer points prove nothing.
constexpr double kInsideMargin = 0.03;

}  // namespace

std::vector<Eigen::Vector3d> PlanePointsForFit(const std::vector<Eigen::Vector3d>& board) {
  std::vector<Eigen::Vector3d> kept;
  const size_t stride = board.size() / kMaxPlanePointsInFit + 1;
  for (size_t i = 0; i < board.size(); i += stride) kept.push_back(board[i]);
  return kept;
}

double AlongBeamPlaneSigma(const std::vector<Eigen::Vector3d>& points, const PlaneFit& plane) {
  double along2 = 0;
  for (const Eigen::Vector3d& p : points)
    along2 += std::pow(plane.Distance(p) / plane.normal.dot(p.normalized()), 2);
  return std::max(kMinFitSigma, std::sqrt(along2 / static_cast<double>(points.size())));
}

void PlaneBasis(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  *u = n.cross(Eigen::Vector3d::UnitZ());
  if (u->norm() < 1e-6) *u = n.cross(Eigen::Vector3d::UnitX());
  u->normalize();
  *v = n.cross(*u).normalized();
}

Eigen::Vector3d InitialCentre(const std::vector<BorderPoint>& border, const std::vector<Gap>& gaps,
                              const PlaneFit& plane, double radius,
                              const std::vector<Eigen::Vector3d>& board) {
  Eigen::Vector3d u, v;
  PlaneBasis(plane.normal, &u, &v);
  const Eigen::Vector3d origin = -plane.offset * plane.normal;  // the plane's point nearest 0
  // Border points come in pairs, one pair a gap.
  struct Chord {
    double mid_u, v, half;
  };
  std::vector<Chord> chords;
  for (size_t i = 0; i + 1 < border.size() && i / 2 < gaps.size(); i += 2) {
    const Eigen::Vector3d a = border[i].point - origin, b = border[i + 1].point - origin;
    chords.push_back({0.5 * (a.dot(u) + b.dot(u)), 0.5 * (a.dot(v) + b.dot(v)),
                      0.5 * std::abs(a.dot(u) - b.dot(u))});
  }
  if (chords.empty()) return origin;
  double cu = 0, mean_v = 0;
  for (const Chord& c : chords) cu += c.mid_u, mean_v += c.v;
  cu /= static_cast<double>(chords.size());
  mean_v /= static_cast<double>(chords.size());
  // Across: (v_i - cv)^2 + half_i^2 = r^2 for every chord; search cv on a fine grid, and keep
  // each local minimum of the cost.
  constexpr int kSteps = 800;
  std::vector<double> cost(kSteps + 1);
  auto cv_at = [&](int k) { return mean_v - radius + 2.0 * radius * k / kSteps; };
  for (int k = 0; k <= kSteps; ++k) {
    cost[static_cast<size_t>(k)] = 0;
    for (const Chord& c : chords) {
      const double e = (c.v - cv_at(k)) * (c.v - cv_at(k)) + c.half * c.half - radius * radius;
      cost[static_cast<size_t>(k)] += e * e;
    }
  }
  // Of the minima, the one whose circle holds the fewest board points (kInsideMargin inside its
  // edge, for the range noise seen in the plane), then the lowest cost.
  auto inside = [&](double cv) {
    const Eigen::Vector2d centre(cu, cv);
    int n = 0;
    for (const Eigen::Vector3d& p : board) {
      const Eigen::Vector2d q((p - origin).dot(u), (p - origin).dot(v));
      if ((q - centre).norm() < radius - kInsideMargin) ++n;
    }
    return n;
  };
  double best_cv = mean_v, best_cost = INFINITY;
  int best_inside = std::numeric_limits<int>::max();
  for (int k = 0; k <= kSteps; ++k) {
    const double c = cost[static_cast<size_t>(k)];
    const bool minimum = (k == 0 || c <= cost[static_cast<size_t>(k - 1)]) &&
                         (k == kSteps || c <= cost[static_cast<size_t>(k + 1)]);
    if (!minimum) continue;
    const int n = inside(cv_at(k));
    if (n < best_inside || (n == best_inside && c < best_cost))
      best_inside = n, best_cost = c, best_cv = cv_at(k);
  }
  return origin + cu * u + best_cv * v;
}

CircleFitResult FitKnownRadiusCircle(const std::vector<BorderPoint>& border,
                                     const std::vector<Eigen::Vector3d>& board,
                                     const Eigen::Vector3d& initial_centre,
                                     const Eigen::Vector3d& initial_normal,
                                     const CircleFitOptions& o,
                                     const std::vector<Eigen::Vector3d>& dark_board) {
  CircleFitResult result;
  double centre[3] = {initial_centre.x(), initial_centre.y(), initial_centre.z()};
  const Eigen::Vector3d n0 = initial_normal.normalized();
  double angles[2] = {std::asin(std::clamp(n0.z(), -1.0, 1.0)), std::atan2(n0.y(), n0.x())};

  ceres::Problem problem;
  double apparent = o.radius;
  for (const BorderPoint& p : border) {
    if (o.max_spot_shrink > 0)
      problem.AddResidualBlock(FreeRadiusBorderCost::Create(p.point, o.border_sigma),
                               new ceres::CauchyLoss(o.robust_scale), centre, angles, &apparent);
    else
      problem.AddResidualBlock(CircleBorderCost::Create(p.point, o.radius, o.border_sigma),
                               new ceres::CauchyLoss(o.robust_scale), centre, angles);
  }
  if (o.max_spot_shrink > 0) {
    problem.SetParameterLowerBound(&apparent, 0, o.radius - o.max_spot_shrink);
    problem.SetParameterUpperBound(&apparent, 0, o.radius);
  }
  for (const Eigen::Vector3d& p : board)
    problem.AddResidualBlock(BoardPlaneCost::Create(p, o.plane_sigma),
                             new ceres::CauchyLoss(o.robust_scale), centre, angles);
  double dark_bias = 0;
  for (const Eigen::Vector3d& p : dark_board)
    problem.AddResidualBlock(DarkBoardPlaneCost::Create(p, o.plane_sigma),
                             new ceres::CauchyLoss(o.robust_scale), centre, angles, &dark_bias);

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = o.max_iterations;
  options.function_tolerance = kFitTolerance;
  options.parameter_tolerance = kFitTolerance;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.iterations = static_cast<int>(summary.iterations.size());
  result.usable = summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  result.code = result.usable ? ReasonCode::kOk : ReasonCode::kNotConverged;
  if (!result.usable) result.verdict = summary.message;

  double n[3];
  CircleAxis(angles, n);
  result.centre = Eigen::Vector3d(centre[0], centre[1], centre[2]);
  result.normal = Eigen::Vector3d(n[0], n[1], n[2]);
  if (result.normal.dot(result.centre) > 0) result.normal = -result.normal;

  // Residuals and the Cauchy weights the solution gave each border point.
  double sum2 = 0;
  for (const BorderPoint& p : border) {
    double r[1];
    BorderResidual(p.point, centre, angles, apparent, 1.0, r);
    const double d = std::abs(r[0]);
    const double s = d / (o.border_sigma * o.robust_scale);
    result.residuals.push_back(d);
    result.weights.push_back(1.0 / (1.0 + s * s));
    sum2 += d * d;
  }
  result.apparent_radius = apparent;
  result.dark_bias = dark_bias;
  result.border_rms = border.empty() ? 0 : std::sqrt(sum2 / static_cast<double>(border.size()));
  if (!o.uncertainty) {
    result.free_radius = o.radius;
    result.free_radius_sigma = INFINITY;
    return result;
  }

  // Covariance of (centre, angles), scaled by how well the sigmas matched the residuals.
  ceres::Covariance::Options cov_options;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{centre, centre},
                                                                 {angles, angles}};
  if (covariance.Compute(blocks, &problem)) {
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> cc;
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> ca;
    covariance.GetCovarianceBlock(centre, centre, cc.data());
    covariance.GetCovarianceBlock(angles, angles, ca.data());
    const int dof = std::max(1, summary.num_residuals - 5);
    const double scale = std::max(1.0, 2.0 * summary.final_cost / dof);
    Eigen::Matrix<double, 3, 2> J;  // d N / d (alpha, beta)
    J << -std::sin(angles[0]) * std::cos(angles[1]), -std::cos(angles[0]) * std::sin(angles[1]),
        -std::sin(angles[0]) * std::sin(angles[1]), std::cos(angles[0]) * std::cos(angles[1]),
        std::cos(angles[0]), 0.0;
    result.centre_covariance = scale * cc;
    result.normal_covariance = scale * J * ca * J.transpose();
  }

  // The radius fitted as well, from the known-radius solution: a check of the target's size.
  double radius = o.radius;
  double c2[3] = {centre[0], centre[1], centre[2]}, a2[2] = {angles[0], angles[1]};
  ceres::Problem free;
  for (const BorderPoint& p : border)
    free.AddResidualBlock(FreeRadiusBorderCost::Create(p.point, o.border_sigma),
                          new ceres::CauchyLoss(o.robust_scale), c2, a2, &radius);
  for (const Eigen::Vector3d& p : board)
    free.AddResidualBlock(BoardPlaneCost::Create(p, o.plane_sigma),
                          new ceres::CauchyLoss(o.robust_scale), c2, a2);
  double free_dark_bias = dark_bias;
  for (const Eigen::Vector3d& p : dark_board)
    free.AddResidualBlock(DarkBoardPlaneCost::Create(p, o.plane_sigma),
                          new ceres::CauchyLoss(o.robust_scale), c2, a2, &free_dark_bias);
  ceres::Solver::Summary free_summary;
  ceres::Solve(options, &free, &free_summary);
  result.free_radius = radius;
  ceres::Covariance free_covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> radius_block = {{&radius, &radius}};
  double radius_variance = 0;
  if (free_covariance.Compute(radius_block, &free) &&
      free_covariance.GetCovarianceBlock(&radius, &radius, &radius_variance)) {
    const int dof = std::max(1, free_summary.num_residuals - 6);
    radius_variance *= std::max(1.0, 2.0 * free_summary.final_cost / dof);
    result.free_radius_sigma = std::sqrt(std::max(0.0, radius_variance));
  } else {
    result.free_radius_sigma = INFINITY;  // not determined by the border (one chord, say)
  }
  return result;
}

}  // namespace ringcal::lidar
