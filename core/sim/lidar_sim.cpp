#include "sim/lidar_sim.h"

#include <cmath>

namespace ringcal::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

float Reflectivity(Surface s) {
  switch (s) {
    case Surface::kBoard:
      return 80.0f;
    case Surface::kRing:
      return 10.0f;
    case Surface::kWall:
      return 40.0f;
    case Surface::kGround:
      return 20.0f;
    case Surface::kNone:
      break;
  }
  return 0.0f;
}

Eigen::Vector3d BeamDirection(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

template <typename Visit>
void ForEachBeam(const LidarModel& lidar, double offset_deg, Visit visit) {
  const int steps =
      static_cast<int>(std::floor((lidar.azimuth_max_deg - lidar.azimuth_min_deg - offset_deg) /
                                  lidar.azimuth_step_deg)) +
      1;
  for (int layer = 0; layer < lidar.layers; ++layer) {
    const double elevation = lidar.Elevation(layer);
    for (int k = 0; k < steps; ++k) {
      const double azimuth =
          (lidar.azimuth_min_deg + offset_deg + k * lidar.azimuth_step_deg) * kDeg;
      visit(layer, BeamDirection(azimuth, elevation));
    }
  }
}

}  // namespace

bool LidarModel::Check(std::string* why) const {
  auto fail = [&](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  if (layers < 1 || layers > 512) return fail("the lidar needs 1 to 512 layers");
  if (!(layer_spacing_deg > 0)) return fail("the layer spacing must be positive");
  if (!(azimuth_step_deg > 0.001)) return fail("the azimuth step must be above 0.001 deg");
  if (!(azimuth_max_deg > azimuth_min_deg)) return fail("the azimuth field of view is empty");
  if (!(range_noise >= 0)) return fail("the range noise must not be negative");
  if (!(dropout >= 0 && dropout < 1)) return fail("the dropout must be in [0, 1)");
  if (!(max_range > 0)) return fail("the maximum range must be positive");
  return true;
}

double LidarModel::Elevation(int layer) const {
  return (elevation_offset_deg + (layer - 0.5 * (layers - 1)) * layer_spacing_deg) * kDeg;
}

Scan SimulateScan(const Scene& scene, const LidarModel& lidar, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> offset(0.0, lidar.azimuth_step_deg);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  const SceneInFrame world(scene, Rigid3::Identity());
  Scan scan;
  scan.has_intensity = scan.has_layer = true;
  ForEachBeam(lidar, offset(rng), [&](int layer, const Eigen::Vector3d& dir) {
    const RayHit hit = world.Cast(Eigen::Vector3d::Zero(), dir);
    const double n = noise(rng);  // drawn for every beam, so one change does not shift the rest
    const double u = unit(rng);
    if (hit.surface == Surface::kNone || hit.distance > lidar.max_range) return;
    if (u < lidar.dropout) return;
    const double range = hit.distance + lidar.range_noise * n;
    if (range <= 0) return;
    const Eigen::Vector3d p = range * dir;
    scan.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                           static_cast<float>(p.z()), Reflectivity(hit.surface), layer});
  });
  return scan;
}

Scan SimulateIdealScan(const Scene& scene, const LidarModel& lidar, double azimuth_offset_deg) {
  const SceneInFrame world(scene, Rigid3::Identity());
  Scan scan;
  scan.has_intensity = scan.has_layer = true;
  ForEachBeam(lidar, azimuth_offset_deg, [&](int layer, const Eigen::Vector3d& dir) {
    const RayHit hit = world.Cast(Eigen::Vector3d::Zero(), dir);
    if (hit.surface == Surface::kNone || hit.distance > lidar.max_range) return;
    const Eigen::Vector3d p = hit.distance * dir;
    scan.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                           static_cast<float>(p.z()), Reflectivity(hit.surface), layer});
  });
  return scan;
}

std::vector<int> BeamsThroughHole(const Scene& scene, const LidarModel& lidar, int board) {
  std::vector<int> count(static_cast<size_t>(lidar.layers), 0);
  const Board& b = scene.boards.at(static_cast<size_t>(board));
  const Rigid3 T_board_lidar = b.T_lidar_board.Inverse();
  ForEachBeam(lidar, 0.0, [&](int layer, const Eigen::Vector3d& dir) {
    const Eigen::Vector3d o = T_board_lidar.translation();
    const Eigen::Vector3d d = T_board_lidar.rotation() * dir;
    if (std::abs(d.z()) < 1e-12) return;
    const double s = -o.z() / d.z();
    if (s <= 0) return;
    const double x = o.x() + s * d.x(), y = o.y() + s * d.y();
    if (x * x + y * y < b.shape.inner_radius * b.shape.inner_radius)
      ++count[static_cast<size_t>(layer)];
  });
  return count;
}

}  // namespace ringcal::sim
