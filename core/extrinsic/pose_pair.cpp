#include "extrinsic/pose_pair.h"

#include <cmath>

namespace ringcal::extrinsic {

PosePair PairFeatures(const PoseObservations& o) {
  PosePair p;
  p.id = o.id;
  for (const Feature& l : o.lidar)
    for (const Feature& c : o.camera)
      if (l.id == c.id) p.features.push_back({l, c});
  return p;
}

PosePair CirclePair(const std::string& id, const Circle3& lidar, const Circle3& camera) {
  PosePair p;
  p.id = id;
  p.features.push_back({Feature::Circle("hole", lidar), Feature::Circle("hole", camera)});
  return p;
}

std::vector<Eigen::Vector3d> SampleCircle(const Circle3& c, int m) {
  const Eigen::Vector3d n = c.normal.normalized();
  // Gram-Schmidt: the axis least aligned with n, made orthogonal to it.
  Eigen::Vector3d seed = Eigen::Vector3d::UnitX();
  if (std::abs(n.x()) > std::abs(n.y())) seed = Eigen::Vector3d::UnitY();
  if (std::abs(n.dot(seed)) > std::abs(n.z())) seed = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u = (seed - seed.dot(n) * n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    const double a = 2 * M_PI * k / m;
    pts.push_back(c.centre + c.radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return pts;
}

}  // namespace ringcal::extrinsic
