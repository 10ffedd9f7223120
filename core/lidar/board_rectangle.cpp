#include "lidar/board_rectangle.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ringcal::lidar {

namespace {

// The fewest edge points and board points inside that a rectangle is fitted to; the starts of its
// turn tried, kTurnStarts over half a turn (a rectangle is the same turned by half a turn); Ceres'
// iterations at most for each.
constexpr size_t kMinEdgePoints = 4, kMinInsidePoints = 3;
constexpr int kTurnStarts = 8;
constexpr int kRectangleIterations = 50;

// How far the plane point (u, v) lies beyond the half sides of a w x h rectangle centred at
// (p[0], p[1]) and turned by p[2], along its width (*x) and its height (*y): negative inside.
template <typename T>
void Excess(const T* p, double u, double v, double w, double h, T* x, T* y) {
  using std::abs;
  using std::cos;
  using std::sin;
  const T du = T(u) - p[0], dv = T(v) - p[1];
  *x = abs(cos(p[2]) * du + sin(p[2]) * dv) - T(w / 2);
  *y = abs(-sin(p[2]) * du + cos(p[2]) * dv) - T(h / 2);
}

// Distance of the plane point (u, v) to the rectangle's sides: inside, to the nearest side;
// outside, to the rectangle.
template <typename T>
T RectangleDistance(const T* p, double u, double v, double w, double h) {
  using std::sqrt;
  T x, y;
  Excess(p, u, v, w, h, &x, &y);
  if (x <= T(0) && y <= T(0)) return x > y ? -x : -y;
  if (x <= T(0)) return y;
  if (y <= T(0)) return x;
  return sqrt(x * x + y * y);
}

struct EdgeCost {
  double u, v, w, h;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = RectangleDistance(p, u, v, w, h);
    return true;
  }
};

// A board point outside the rectangle costs its distance to it; inside, nothing.
struct InsideCost {
  double u, v, w, h, weight;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    T x, y;
    Excess(p, u, v, w, h, &x, &y);
    const T ox = x > T(0) ? x : T(0), oy = y > T(0) ? y : T(0);
    r[0] = T(weight) * (ox + oy);
    return true;
  }
};

// m: the scale of the Huber loss on edge residuals, about 3 sigma of a corrected edge point
// (half a VLP-16 azimuth step at 5 m, uniform, with the range noise's share in the plane).
constexpr double kEdgeHuber = 0.01;
// Weight of a board point outside the rectangle against an edge point's residual: many points
// hold the rectangle around the board, few edge points place it.
constexpr double kInsideWeight = 0.3;

}  // namespace

RectangleFit FitBoardRectangle(const PlaneFit& plane, const std::vector<Eigen::Vector3d>& edges,
                               const std::vector<Eigen::Vector3d>& inside, double width,
                               double height) {
  RectangleFit f;
  if (edges.size() < kMinEdgePoints || inside.size() < kMinInsidePoints) return f;
  const Eigen::Vector3d n = plane.normal.normalized();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : inside) mean += p / static_cast<double>(inside.size());
  // In-plane axes: the board's points' principal ones (a uniformly sampled rectangle's axes are
  // its sides'); the fit starts from either way round.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : inside) {
    Eigen::Vector3d d = p - mean;
    d -= d.dot(n) * n;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d e1 =
      (eig.eigenvectors().col(2) - eig.eigenvectors().col(2).dot(n) * n).normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  auto to_plane = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d((p - mean).dot(e1), (p - mean).dot(e2));
  };
  std::vector<Eigen::Vector2d> e, in;
  for (const Eigen::Vector3d& p : edges) e.push_back(to_plane(p));
  for (const Eigen::Vector3d& p : inside) in.push_back(to_plane(p));

  double best_cost = INFINITY;
  double best[3] = {0, 0, 0};
  // The major axis is the height's (it is the longer side when height > width) or, seen partly,
  // either: both starts, and a few turns between, each fitted.
  for (int start = 0; start < kTurnStarts; ++start) {
    double p[3] = {0, 0, (height >= width ? M_PI / 2 : 0.0) + start * M_PI / kTurnStarts};
    ceres::Problem problem;
    for (const Eigen::Vector2d& q : e)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EdgeCost, 1, 3>(
                                   new EdgeCost{q.x(), q.y(), width, height}),
                               new ceres::HuberLoss(kEdgeHuber), p);
    for (const Eigen::Vector2d& q : in)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<InsideCost, 1, 3>(
                                   new InsideCost{q.x(), q.y(), width, height, kInsideWeight}),
                               nullptr, p);
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = kRectangleIterations;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (summary.IsSolutionUsable() && summary.final_cost < best_cost) {
      best_cost = summary.final_cost;
      std::copy(p, p + 3, best);
    }
  }
  if (!std::isfinite(best_cost)) return f;
  // The rectangle's frame: x along the width, y along the height (theta turns the width's axis
  // from e1).
  const double c = std::cos(best[2]), s = std::sin(best[2]);
  f.centre = mean + best[0] * e1 + best[1] * e2;
  f.axis_width = (c * e1 + s * e2).normalized();
  f.axis_height = n.cross(f.axis_width);
  const double hw = width / 2, hh = height / 2;
  f.corners = {f.centre - hw * f.axis_width - hh * f.axis_height,
               f.centre + hw * f.axis_width - hh * f.axis_height,
               f.centre + hw * f.axis_width + hh * f.axis_height,
               f.centre - hw * f.axis_width + hh * f.axis_height};
  double sum2 = 0;
  for (const Eigen::Vector2d& q : e) {
    const double r = RectangleDistance(best, q.x(), q.y(), width, height);
    f.residuals.push_back(r);
    sum2 += r * r;
  }
  f.edge_rms = std::sqrt(sum2 / static_cast<double>(e.size()));
  f.Accept();
  return f;
}

}  // namespace ringcal::lidar
