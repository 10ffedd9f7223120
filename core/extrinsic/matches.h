// The correspondences of the refinement under the current transform: every lidar measurement
// of a feature matched to where the camera's same feature is nearest. Each is one residual
// r = P (c - T l): the camera point c, the lidar point l and a projector P that keeps what the
// correspondence constrains (all of it for circle points, the normal's part for a point on a
// plane, the part across the edge in the camera board's plane for a point on a board edge).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "extrinsic/pose_pair.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

enum class MatchKind { kCircle = 0, kPlane = 1, kEdge = 2 };
constexpr int kMatchKinds = 3;

struct Match {
  size_t pose = 0;
  MatchKind kind = MatchKind::kCircle;
  Eigen::Vector3d lidar = Eigen::Vector3d::Zero();   // lidar frame
  Eigen::Vector3d camera = Eigen::Vector3d::Zero();  // camera frame
  Eigen::Matrix3d projector = Eigen::Matrix3d::Identity();
  // An edge point's: the unit direction out of the board across its edge (camera frame); zero
  // for the others and for an edge point matched to a corner.
  Eigen::Vector3d outward = Eigen::Vector3d::Zero();
  Eigen::Vector3d Residual(const Rigid3& T) const { return projector * (camera - T * lidar); }
};

// A board's lidar points taken into the refinement, evenly, per pose: its plane has three
// degrees of freedom, and a few hundred points fix them to well under the range noise.
constexpr size_t kMaxSurfacePoints = 200;

// Matches of every feature pair of every pose under T; m points sampled on each lidar circle.
// The camera board's edges are moved out by EdgeOffset times each edge point's range: a lidar
// beam is no ray but a spot, and a spot that touches the board returns from it (its strongest
// return, the wall behind being far), so the lidar sees the board larger by the spot's radius,
// an angle times the range (5 mm at 2 m on the real recording, docs/real-data).
std::vector<Match> MatchFeatures(const std::vector<PosePair>& poses, const Rigid3& T, int m);

// How far out of the camera's board outline the lidar's edge points lie under T, per metre of
// their range (rad, the spot's half-angle): the median of their signed offsets across the edges
// over their ranges (0 without edges).
double EdgeOffset(const std::vector<PosePair>& poses, const Rigid3& T);

// The median norm of a kind's residuals over its noise sigma, for Gaussian noise in the
// dimensions it keeps (3 for circle points, 1 for a plane, 1 across an edge).
double MedianNormPerSigma(MatchKind kind);

// Each kind's robust noise scale under T: its residuals' median norm over MedianNormPerSigma, never
// below min_scale (m); 0 for a kind without matches.
std::array<double, kMatchKinds> NoiseScales(const std::vector<Match>& matches, const Rigid3& T,
                                            double min_scale);
// The first kind's scale that is not 0 (circle points, else plane points): the unit the kinds'
// residuals are counted in.
double ReferenceScale(const std::array<double, kMatchKinds>& scales);

// Tukey's biweight of a residual of norm r at noise scale `scale`, c in units of it: 0..1.
inline double TukeyWeight(double r, double scale, double c) {
  const double u = r / (c * scale);
  return u < 1 ? (1 - u * u) * (1 - u * u) : 0.0;
}

}  // namespace ringcal::extrinsic
