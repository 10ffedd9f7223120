#include "sim/contours.h"

#include <cmath>

#include "camera/projection.h"

namespace ringcal::sim {

std::vector<Eigen::Vector2d> RingContour(const Board& board, const Rigid3& T_camera_lidar,
                                         const Intrinsics& intrinsics, double radius, int count,
                                         double sigma_px, std::mt19937_64& rng) {
  const Rigid3 T_camera_board = T_camera_lidar * board.T_lidar_board;
  std::vector<Eigen::Vector3d> circle;
  circle.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double a = 2 * M_PI * k / count;
    circle.push_back(T_camera_board *
                     Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 0));
  }
  std::vector<Eigen::Vector2d> pixels = ProjectPoints(intrinsics, circle);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (Eigen::Vector2d& q : pixels) {
    const double nx = noise(rng), ny = noise(rng);
    q += sigma_px * Eigen::Vector2d(nx, ny);
  }
  return pixels;
}

Intrinsics PerturbIntrinsics(const Intrinsics& k, double focal_sigma, double centre_sigma_px,
                             std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  Intrinsics out = k;
  out.fx *= 1.0 + focal_sigma * noise(rng);
  out.fy *= 1.0 + focal_sigma * noise(rng);
  out.cx += centre_sigma_px * noise(rng);
  out.cy += centre_sigma_px * noise(rng);
  return out;
}

}  // namespace ringcal::sim
