#include "extrinsic/matches.h"

#include <algorithm>

namespace ringcal::extrinsic {

namespace {

// Each lidar circle point, under T, is matched to its nearest point on the same pose's camera
// circle. The paper matches to the nearest of m sampled camera points; the exact nearest point is
// that scheme's limit and leaves no residual from the sampling (with m = 36 the points are 4 cm
// apart on the hole's circle, which alone left residuals of up to 2 cm).
Eigen::Vector3d NearestOnCircle(const Circle3& c, const Eigen::Vector3d& x) {
  const Eigen::Vector3d n = c.normal.normalized();
  Eigen::Vector3d in_plane = x - c.centre;
  in_plane -= in_plane.dot(n) * n;
  if (in_plane.norm() < 1e-12) in_plane = n.unitOrthogonal();
  return c.centre + c.radius * in_plane.normalized();
}

// A lidar edge point under T against the nearest of the camera outline's edges: across the edge
// where its foot falls inside it, the whole offset to the corner beyond its ends.
Match MatchEdge(size_t pose, const Eigen::Vector3d& lidar, const Eigen::Vector3d& x,
                const std::vector<Segment3>& outline) {
  Match best;
  best.pose = pose;
  best.kind = MatchKind::kEdge;
  best.lidar = lidar;
  double nearest = INFINITY;
  for (const Segment3& s : outline) {
    const Eigen::Vector3d d = s.b - s.a;
    const double length2 = d.squaredNorm();
    if (length2 <= 0) continue;
    const double u = (x - s.a).dot(d) / length2;
    const Eigen::Vector3d foot = s.a + std::clamp(u, 0.0, 1.0) * d;
    const double distance = (x - foot).norm();
    if (distance >= nearest) continue;
    nearest = distance;
    best.camera = foot;
    const Eigen::Vector3d unit = d / std::sqrt(length2);
    best.projector = u > 0 && u < 1
                         ? Eigen::Matrix3d(Eigen::Matrix3d::Identity() - unit * unit.transpose())
                         : Eigen::Matrix3d::Identity();
  }
  return best;
}

}  // namespace

double MedianNormPerSigma(MatchKind kind) {
  switch (kind) {
    case MatchKind::kCircle:
      return 1.538;  // chi with 3 degrees of freedom
    case MatchKind::kPlane:
      return 0.6745;  // |N(0, 1)|
    case MatchKind::kEdge:
      return 1.1774;  // chi with 2
  }
  return 1.0;
}

std::array<double, kMatchKinds> NoiseScales(const std::vector<Match>& matches, const Rigid3& T,
                                            double min_scale) {
  std::array<std::vector<double>, kMatchKinds> norms;
  for (const Match& m : matches) norms[static_cast<int>(m.kind)].push_back(m.Residual(T).norm());
  std::array<double, kMatchKinds> scale{};
  for (int k = 0; k < kMatchKinds; ++k) {
    std::vector<double>& v = norms[k];
    if (v.empty()) continue;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    scale[k] = std::max(min_scale, v[v.size() / 2] / MedianNormPerSigma(MatchKind(k)));
  }
  return scale;
}

double ReferenceScale(const std::array<double, kMatchKinds>& scales) {
  for (double s : scales)
    if (s > 0) return s;
  return 0;
}

std::vector<Match> MatchFeatures(const std::vector<PosePair>& poses, const Rigid3& T, int m) {
  std::vector<Match> matches;
  for (size_t i = 0; i < poses.size(); ++i)
    for (const FeaturePair& f : poses[i].features) {
      if (f.lidar.IsCircle() && f.camera.IsCircle())
        for (const Eigen::Vector3d& l : SampleCircle(f.lidar, m))
          matches.push_back({i, MatchKind::kCircle, l, NearestOnCircle(f.camera, T * l),
                             Eigen::Matrix3d::Identity()});
      if (!f.lidar.surface.empty() && f.camera.normal.squaredNorm() > 0) {
        const Eigen::Vector3d n = f.camera.normal.normalized();
        const size_t every = (f.lidar.surface.size() + kMaxSurfacePoints - 1) / kMaxSurfacePoints;
        for (size_t k = 0; k < f.lidar.surface.size(); k += every)
          matches.push_back(
              {i, MatchKind::kPlane, f.lidar.surface[k], f.camera.centre, n * n.transpose()});
      }
      if (!f.lidar.edges.empty() && !f.camera.outline.empty())
        for (const Eigen::Vector3d& l : f.lidar.edges) {
          const Match edge = MatchEdge(i, l, T * l, f.camera.outline);
          if (edge.camera.allFinite() && edge.camera.squaredNorm() > 0) matches.push_back(edge);
        }
    }
  return matches;
}

}  // namespace ringcal::extrinsic
