#include "pipeline/pose_regions.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "lidar/hole_verdicts.h"

namespace ringcal::pipeline {

LidarBox BoxAroundTarget(const TargetSpec& target, const Eigen::Vector3d& point) {
  const double half = lidar::BoardHalfDiagonal(target) + kPickedBoxMargin;
  LidarBox box;
  for (int i = 0; i < 3; ++i) {
    box.min[static_cast<size_t>(i)] = point[i] - half;
    box.max[static_cast<size_t>(i)] = point[i] + half;
  }
  return box;
}

namespace {

// The widest empty sector (rad) between the angles around the ray, sorted.
double WidestGap(std::vector<double> angles) {
  std::sort(angles.begin(), angles.end());
  double widest = 2 * M_PI - (angles.back() - angles.front());
  for (size_t i = 1; i < angles.size(); ++i) widest = std::max(widest, angles[i] - angles[i - 1]);
  return widest;
}

}  // namespace

Eigen::Vector3d TargetAlongRay(const std::vector<Eigen::Vector3d>& points,
                               const Eigen::Vector3d& eye, const Eigen::Vector3d& picked,
                               const TargetSpec& target) {
  if (!target.IsRing() || (picked - eye).norm() < 1e-9) return picked;
  const Eigen::Vector3d d = (picked - eye).normalized();
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
  const double far = (picked - eye).dot(d) - kPickDepthWindow;
  struct Near {
    double depth, angle;
  };
  std::vector<Near> near;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = p - eye;
    const double depth = q.dot(d);
    if (depth <= 0 || depth >= far) continue;
    const Eigen::Vector3d off = q - depth * d;
    if (off.norm() < target.outer_radius)
      near.push_back({depth, std::atan2(off.dot(v), off.dot(u))});
  }
  std::sort(near.begin(), near.end(),
            [](const Near& a, const Near& b) { return a.depth < b.depth; });
  for (size_t i = 0; i < near.size(); ++i) {
    std::vector<double> angles;
    double sum = 0;
    const double deepest = near[i].depth + 2 * target.outer_radius;
    for (size_t j = i; j < near.size() && near[j].depth <= deepest; ++j) {
      angles.push_back(near[j].angle);
      sum += near[j].depth;
    }
    if (static_cast<int>(angles.size()) >= kPickMinPoints &&
        WidestGap(angles) < kPickMaxGapDeg * M_PI / 180)
      return eye + d * (sum / static_cast<double>(angles.size()));
  }
  return picked;
}

}  // namespace ringcal::pipeline
