#include "sim/scene.h"

#include <cmath>

namespace ringcal::sim {

namespace {

// m: hits nearer than this along a ray are the ray's own origin (a point on a surface cast from
// again), not a surface in its way.
constexpr double kMinHitDistanceM = 1e-9;

}  // namespace

bool BoardShape::DarkSquareAt(double x, double y) const {
  if (!chessboard) return false;
  const double u = x + 0.5 * chessboard->PatternSize(0), v = y + 0.5 * chessboard->PatternSize(1);
  if (u < 0 || v < 0 || u >= chessboard->PatternSize(0) || v >= chessboard->PatternSize(1))
    return false;
  const auto i = static_cast<long>(std::floor(u / chessboard->square));
  const auto j = static_cast<long>(std::floor(v / chessboard->square));
  return (i + j) % 2 == 0;
}

SceneInFrame::SceneInFrame(const Scene& scene, const Rigid3& T_frame_lidar) {
  const Rigid3 T_lidar_frame = T_frame_lidar.Inverse();
  for (const Board& b : scene.boards) {
    const Rigid3 T_board_frame = b.T_lidar_board.Inverse() * T_lidar_frame;
    boards_.push_back({T_board_frame.RotationMatrix(), T_board_frame.translation(), b.shape});
  }
  // A plane n . p_lidar = d becomes (R n) . p_frame = d + (R n) . t in the frame.
  auto add_plane = [&](const Eigen::Vector3d& n_lidar, double d_lidar, Surface surface) {
    const Eigen::Vector3d n = T_frame_lidar.rotation() * n_lidar;
    planes_.push_back({n, d_lidar + n.dot(T_frame_lidar.translation()), surface});
  };
  add_plane(Eigen::Vector3d::UnitX(), scene.wall_distance, Surface::kWall);
  if (scene.room) {
    add_plane(-Eigen::Vector3d::UnitX(), scene.wall_distance, Surface::kWall);
    add_plane(Eigen::Vector3d::UnitY(), scene.wall_distance, Surface::kWall);
    add_plane(-Eigen::Vector3d::UnitY(), scene.wall_distance, Surface::kWall);
  }
  if (scene.ground_height)
    add_plane(Eigen::Vector3d::UnitZ(), -*scene.ground_height, Surface::kGround);
}

RayHit SceneInFrame::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  RayHit best;
  best.distance = INFINITY;
  for (size_t i = 0; i < boards_.size(); ++i) {
    const FramedBoard& b = boards_[i];
    const Eigen::Vector3d o = b.R_board_frame * origin + b.t_board_frame;
    const Eigen::Vector3d d = b.R_board_frame * direction;
    if (std::abs(d.z()) < kParallelRayEpsilon) continue;
    const double s = -o.z() / d.z();
    if (s <= kMinHitDistanceM || s >= best.distance) continue;
    const double x = o.x() + s * d.x(), y = o.y() + s * d.y();
    if (std::abs(x) > b.shape.width / 2 || std::abs(y) > b.shape.height / 2) continue;
    const double rho2 = x * x + y * y;
    const double inner2 = b.shape.inner_radius * b.shape.inner_radius;
    if (b.shape.has_hole && rho2 < inner2) continue;  // through the hole
    const bool ring =
        b.shape.has_ring && rho2 >= inner2 && rho2 <= b.shape.outer_radius * b.shape.outer_radius;
    const Surface surface = ring                         ? Surface::kRing
                            : b.shape.DarkSquareAt(x, y) ? Surface::kSquare
                                                         : Surface::kBoard;
    best = {surface, s, static_cast<int>(i)};
  }
  for (const Plane& p : planes_) {
    const double den = p.normal.dot(direction);
    if (std::abs(den) < kParallelRayEpsilon) continue;
    const double s = (p.offset - p.normal.dot(origin)) / den;
    if (s <= kMinHitDistanceM || s >= best.distance) continue;
    best = {p.surface, s, -1};
  }
  if (!std::isfinite(best.distance)) return {};
  return best;
}

RayHit CastRay(const Scene& scene, const Eigen::Vector3d& origin,
               const Eigen::Vector3d& direction) {
  return SceneInFrame(scene, Rigid3::Identity()).Cast(origin, direction);
}

}  // namespace ringcal::sim
