#include "lidar/hole_posterior.h"

#include <algorithm>
#include <cmath>

namespace ringcal::lidar {

namespace {

// Each point's position in the plane is known to kInPlaneSigma (m: the plane's error; the range
// noise is along the beam, which the projection follows). A point inside the hole (or a beam
// through outside it) has kStrayPointChance of being a stray return rather than proof against the
// place. Mass beyond
// kMaxEdgeMass at the grid's edge means the grid missed part of the posterior.
constexpr double kInPlaneSigma = 0.003;
constexpr double kStrayPointChance = 1e-3;
constexpr double kMaxEdgeMass = 0.01;
// Sigmas of kInPlaneSigma beyond which a point is surely on its side of an edge: its chance to be
// on the other side, 3e-5, is far below kStrayPointChance.
constexpr double kSureSigmas = 4.0;

}  // namespace

CentrePosterior PosteriorOfCentre(const std::vector<Eigen::Vector2d>& q,
                                  const std::vector<Eigen::Vector2d>& through,
                                  const Eigen::Vector2d& c0, double r, double half_width,
                                  double step) {
  // The points and beams that can fall on either side of an edge somewhere on the grid.
  const auto can_cross = [&](const Eigen::Vector2d& p) {
    return std::abs((p - c0).norm() - r) <
           half_width * std::sqrt(2.0) + kSureSigmas * kInPlaneSigma;
  };
  std::vector<Eigen::Vector2d> near, near_through;
  for (const Eigen::Vector2d& p : q)
    if (can_cross(p)) near.push_back(p);
  for (const Eigen::Vector2d& p : through)
    if (can_cross(p)) near_through.push_back(p);
  const int n = static_cast<int>(std::lround(half_width / step));
  const int side = 2 * n + 1;
  std::vector<double> log_post(static_cast<size_t>(side * side), 0.0);
  double top = -INFINITY;
  for (int iy = 0; iy < side; ++iy)
    for (int ix = 0; ix < side; ++ix) {
      const Eigen::Vector2d c = c0 + step * Eigen::Vector2d(ix - n, iy - n);
      double l = 0;
      for (const Eigen::Vector2d& p : near) {
        const double x = ((p - c).norm() - r) / kInPlaneSigma;
        if (x > kSureSigmas) continue;  // surely outside: a factor of 1
        const double outside = x < -kSureSigmas ? 0.0 : 0.5 * std::erfc(-x / M_SQRT2);
        l += std::log(std::max(outside, kStrayPointChance));
      }
      for (const Eigen::Vector2d& p : near_through) {
        const double x = ((p - c).norm() - r) / kInPlaneSigma;
        if (x < -kSureSigmas) continue;  // surely inside
        const double inside = x > kSureSigmas ? 0.0 : 0.5 * std::erfc(x / M_SQRT2);
        l += std::log(std::max(inside, kStrayPointChance));
      }
      log_post[static_cast<size_t>(iy * side + ix)] = l;
      top = std::max(top, l);
    }
  CentrePosterior post;
  double mass = 0, edge_mass = 0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
  for (int iy = 0; iy < side; ++iy)
    for (int ix = 0; ix < side; ++ix) {
      const double w = std::exp(log_post[static_cast<size_t>(iy * side + ix)] - top);
      const Eigen::Vector2d c = c0 + step * Eigen::Vector2d(ix - n, iy - n);
      mass += w;
      sum += w * c;
      sum2 += w * c * c.transpose();
      if (ix == 0 || iy == 0 || ix == side - 1 || iy == side - 1) edge_mass += w;
    }
  post.mean = sum / mass;
  post.covariance = sum2 / mass - post.mean * post.mean.transpose();
  // The grid's own resolution: a uniform cell's variance.
  post.covariance += Eigen::Matrix2d::Identity() * step * step / 12.0;
  post.clipped = edge_mass > kMaxEdgeMass * mass;
  return post;
}

}  // namespace ringcal::lidar
