#include "extrinsic/matches.h"

#include <algorithm>

namespace ringcal::extrinsic {

namespace {

// Camera circle points a pose's edge offset is measured at (EdgeOffset): eight around the circle
// find its mean offset; the offset is a bias of the whole edge, not a per-point residual.
constexpr int kEdgeOffsetPointsPerCircle = 8;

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

// A lidar edge point under T against the nearest of the camera outline's edges, in the camera
// board's plane (normal n): across the edge where its foot falls inside it, the whole in-plane
// offset to the corner beyond its ends. Not out of the plane: the lidar put its edge points on
// its own board plane, whose error the board's points already carry, once.
Match MatchEdge(size_t pose, const Eigen::Vector3d& lidar, const Eigen::Vector3d& x,
                const std::vector<Segment3>& outline, const Eigen::Vector3d& n,
                const Eigen::Vector3d& centre) {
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
    Eigen::Vector3d across = n.cross(d).normalized();
    if (across.dot(foot - centre) < 0) across = -across;
    const bool inside = u > 0 && u < 1;
    best.projector = inside ? Eigen::Matrix3d(across * across.transpose())
                            : Eigen::Matrix3d(Eigen::Matrix3d::Identity() - n * n.transpose());
    best.outward = inside ? across : Eigen::Vector3d::Zero();
  }
  return best;
}

// The median signed offset out of the camera's outline of the edge matches, per metre of their
// range (rad).
double EdgeOffset(const std::vector<Match>& matches, const Rigid3& T) {
  std::vector<double> out;
  for (const Match& mt : matches)
    if (mt.kind == MatchKind::kEdge && mt.outward.squaredNorm() > 0 && mt.lidar.norm() > 0)
      out.push_back(mt.outward.dot(T * mt.lidar - mt.camera) / mt.lidar.norm());
  if (out.empty()) return 0.0;
  std::nth_element(out.begin(), out.begin() + out.size() / 2, out.end());
  return out[out.size() / 2];
}

}  // namespace

double MedianNormPerSigma(MatchKind kind) {
  switch (kind) {
    case MatchKind::kCircle:
      return 1.538;  // chi with 3 degrees of freedom
    case MatchKind::kPlane:
      return 0.6745;  // |N(0, 1)|
    case MatchKind::kEdge:
      return 0.6745;  // |N(0, 1)|: across the edge, in the board's plane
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

namespace {

// The matches with the camera's edges where the camera measured them.
std::vector<Match> UnshiftedMatches(const std::vector<PosePair>& poses, const Rigid3& T, int m) {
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
      if (!f.lidar.edges.empty() && !f.camera.outline.empty() && f.camera.normal.squaredNorm() > 0)
        for (const Eigen::Vector3d& l : f.lidar.edges) {
          const Match edge = MatchEdge(i, l, T * l, f.camera.outline, f.camera.normal.normalized(),
                                       f.camera.centre);
          if (edge.camera.allFinite() && edge.camera.squaredNorm() > 0) matches.push_back(edge);
        }
    }
  return matches;
}

}  // namespace

std::vector<Match> MatchFeatures(const std::vector<PosePair>& poses, const Rigid3& T, int m) {
  std::vector<Match> matches = UnshiftedMatches(poses, T, m);
  const double offset = EdgeOffset(matches, T);
  for (Match& mt : matches) mt.camera += offset * mt.lidar.norm() * mt.outward;
  return matches;
}

double EdgeOffset(const std::vector<PosePair>& poses, const Rigid3& T) {
  return EdgeOffset(UnshiftedMatches(poses, T, kEdgeOffsetPointsPerCircle), T);
}

}  // namespace ringcal::extrinsic
