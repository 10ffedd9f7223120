#include "extrinsic/next_pose.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "camera/projection.h"
#include "extrinsic/pose_pair.h"
#include "geometry/rotation.h"

namespace ringcal::extrinsic {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kDeg = M_PI / 180;
// The candidates' grid: distances and elevations over the used poses' span widened by this
// fraction of it each way (a little beyond what the rig has shown it sees), so many steps each.
constexpr double kSpanWidening = 0.2;
constexpr int kDistanceSteps = 7, kElevationSteps = 3;
constexpr double kNearestRangeM = 0.5;  // no board nearer than this to the lidar
constexpr double kBearingStepDeg = 5, kBearingMaxDeg = 85;
// Turns users hold a board at: about the vertical, and tipped back or forward (deg).
constexpr double kYawsDeg[] = {-30, -15, 0, 15, 30};
constexpr double kPitchesDeg[] = {-20, 0, 20};
// A candidate counts when both sensors see the board's face within this angle of their ray (deg)
// and its whole outline lies inside the image by this fraction of the image's shorter side: a
// board is placed by eye, and the transform the check uses is the estimate, not the truth.
constexpr double kMaxViewAngleDeg = 60;
constexpr double kImageMarginFraction = 0.05;
constexpr int kCirclePoints = 16;
// m: a candidate's circle nearer the camera's plane than this is not in view (a pinhole takes
// points ahead only, and a fisheye's board in front of it too).
constexpr double kMinCameraDepthM = 0.1;

// An orthonormal basis whose third column is the unit `z`.
Eigen::Matrix3d BasisAlong(const Eigen::Vector3d& z) {
  const Eigen::Vector3d e = z.normalized();
  const Eigen::Vector3d helper =
      std::abs(e.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d a = e.cross(helper).normalized();
  Eigen::Matrix3d b;
  b << a, e.cross(a), e;
  return b;
}

Mat6 ClampPsd(const Mat6& m) {
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (m + m.transpose()));
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() *
         es.eigenvectors().transpose();
}

// How each covariance scales with the distance d, along the basis' axes (across, across, along
// the ray): the camera centre d, d, d^2; the lidar centre d, d and sqrt(d) (its range noise is the
// same at any distance, averaged over fewer points farther off); both normals d.
Eigen::Vector3d CameraCentreScale(double d) {
  return {d, d, d * d};
}
Eigen::Vector3d LidarCentreScale(double d) {
  return {d, d, std::sqrt(d)};
}
Eigen::Vector3d NormalScale(double d) {
  return {d, d, d};
}

// `cov` expressed along `basis` with each axis divided by its scale: what every pose shares.
Eigen::Matrix3d Normalise(const Eigen::Matrix3d& cov, const Eigen::Matrix3d& basis,
                          const Eigen::Vector3d& scale) {
  const Eigen::Matrix3d inv = scale.cwiseInverse().asDiagonal();
  return inv * basis.transpose() * cov * basis * inv;
}

Eigen::Matrix3d Denormalise(const Eigen::Matrix3d& shared, const Eigen::Matrix3d& basis,
                            const Eigen::Vector3d& scale) {
  const Eigen::Matrix3d s = scale.asDiagonal();
  return basis * s * shared * s * basis.transpose();
}

// The circle's points, lidar frame, inside the image with the margin once in the camera frame.
bool CircleInImage(const Rigid3& T, const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                   double radius, const Intrinsics& k) {
  const double w = k.image_width > 0 ? k.image_width : 2 * k.cx;
  const double h = k.image_height > 0 ? k.image_height : 2 * k.cy;
  const double margin = kImageMarginFraction * std::min(w, h);
  const Eigen::Matrix3d b = BasisAlong(normal);
  for (int i = 0; i < kCirclePoints; ++i) {
    const double a = 2 * M_PI * i / kCirclePoints;
    const Eigen::Vector3d p =
        T * (centre + radius * (std::cos(a) * b.col(0) + std::sin(a) * b.col(1)));
    if (p.z() <= kMinCameraDepthM) return false;
    const Eigen::Vector2d q = ProjectPoint(k, p);
    if (!q.allFinite() || q.x() < margin || q.y() < margin || q.x() > w - margin ||
        q.y() > h - margin)
      return false;
  }
  return true;
}

struct Shared {  // the used poses' normalised covariances, averaged
  Eigen::Matrix3d camera_centre = Eigen::Matrix3d::Zero(), lidar_centre = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d camera_normal = Eigen::Matrix3d::Zero(), lidar_normal = Eigen::Matrix3d::Zero();
};

}  // namespace

const char* AxisName(int axis) {
  static const char* const kNames[] = {"camera x (right)", "camera y (down)", "camera z (forward)"};
  return axis >= 0 && axis < 3 ? kNames[axis] : "?";
}

Mat6 CircleInformation(const Rigid3& T, const Eigen::Vector3d& lidar_centre,
                       const Eigen::Vector3d& lidar_normal, const Eigen::Matrix3d& cc,
                       const Eigen::Matrix3d& cl, const Eigen::Matrix3d& nc,
                       const Eigen::Matrix3d& nl) {
  const Eigen::Matrix3d R = T.RotationMatrix();
  Mat6 info = Mat6::Zero();
  // The centre: R exp([w]x) c + t + dt - c_camera ~ r - R [c]x w + dt.
  Eigen::Matrix<double, 3, 6> jc;
  jc << -R * Skew(lidar_centre), Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d sc = cc + R * cl * R.transpose();
  Eigen::FullPivLU<Eigen::Matrix3d> lu(sc);
  if (lu.isInvertible()) info += jc.transpose() * lu.inverse() * jc;
  // The normal, across itself (a unit vector moves in its tangent plane only).
  const Eigen::Vector3d n = R * lidar_normal;
  const Eigen::Matrix<double, 3, 2> across = BasisAlong(n).leftCols<2>();
  Eigen::Matrix<double, 2, 6> jn = Eigen::Matrix<double, 2, 6>::Zero();
  jn.leftCols<3>() = -across.transpose() * R * Skew(lidar_normal);
  const Eigen::Matrix2d sn = across.transpose() * (nc + R * nl * R.transpose()) * across;
  if (sn.determinant() > 1e-30) info += jn.transpose() * sn.inverse() * jn;
  return info;
}

std::optional<NextPoseHint> SuggestNextPose(const std::vector<PosePair>& used, const Rigid3& T,
                                            const Mat6& covariance, const Intrinsics& k,
                                            double outline_radius) {
  const Eigen::Matrix3d R = T.RotationMatrix();
  Mat6 info = Mat6::Zero();
  Shared shared;
  int n = 0;
  double radius = 0, d_min = INFINITY, d_max = 0, el_min = INFINITY, el_max = -INFINITY;
  for (const PosePair& p : used) {
    if (p.features.empty() || !p.features.front().lidar.IsCircle()) continue;
    const Feature& l = p.features.front().lidar;
    const Feature& c = p.features.front().camera;
    if (!(l.centre_covariance.trace() > 0) || !(c.centre_covariance.trace() > 0)) continue;
    info += CircleInformation(T, l.centre, l.normal, c.centre_covariance, l.centre_covariance,
                              c.normal_covariance, l.normal_covariance);
    const double dc = c.centre.norm(), dl = l.centre.norm();
    shared.camera_centre +=
        Normalise(c.centre_covariance, BasisAlong(c.centre), CameraCentreScale(dc));
    shared.lidar_centre +=
        Normalise(l.centre_covariance, BasisAlong(l.centre), LidarCentreScale(dl));
    shared.camera_normal += Normalise(c.normal_covariance, BasisAlong(c.centre), NormalScale(dc));
    shared.lidar_normal += Normalise(l.normal_covariance, BasisAlong(l.centre), NormalScale(dl));
    radius = l.radius;
    d_min = std::min(d_min, dl);
    d_max = std::max(d_max, dl);
    const double el = std::atan2(l.centre.z(), l.centre.head<2>().norm());
    el_min = std::min(el_min, el);
    el_max = std::max(el_max, el);
    ++n;
  }
  // Three circles fix the transform; with fewer the poses' own information is singular.
  if (n < 3) return std::nullopt;
  for (Eigen::Matrix3d* m :
       {&shared.camera_centre, &shared.lidar_centre, &shared.camera_normal, &shared.lidar_normal})
    *m /= n;
  Eigen::FullPivLU<Mat6> lu(info);
  if (!lu.isInvertible()) return std::nullopt;
  // What no pose shrinks: the reported covariance beyond the poses' own information.
  const Mat6 rest = ClampPsd(Mat6(covariance - lu.inverse()));

  NextPoseHint best;
  const Eigen::Vector3d now = covariance.diagonal().tail<3>().cwiseMax(0.0).cwiseSqrt();
  Eigen::Index axis = 0;
  now.maxCoeff(&axis);
  best.axis = static_cast<int>(axis);
  best.sigma_now = now(best.axis);
  best.sigma_after = INFINITY;
  const double d_span = d_max - d_min, el_span = el_max - el_min;
  const double d_lo = std::max(kNearestRangeM, d_min - kSpanWidening * d_span);
  const double d_hi = d_max + kSpanWidening * d_span;
  const double el_lo = el_min - kSpanWidening * el_span, el_hi = el_max + kSpanWidening * el_span;
  const double cos_view = std::cos(kMaxViewAngleDeg * kDeg);
  for (int i = 0; i < kDistanceSteps; ++i) {
    const double d = d_lo + (d_hi - d_lo) * i / (kDistanceSteps - 1);
    for (int e = 0; e < kElevationSteps; ++e) {
      const double el = el_lo + (el_hi - el_lo) * e / (kElevationSteps - 1);
      for (double az = -kBearingMaxDeg; az <= kBearingMaxDeg + 1e-9; az += kBearingStepDeg) {
        const Eigen::Vector3d centre(d * std::cos(el) * std::cos(az * kDeg),
                                     d * std::cos(el) * std::sin(az * kDeg), d * std::sin(el));
        const Eigen::Vector3d cam = T * centre;
        if (cam.z() <= 0) continue;
        const Eigen::Vector3d facing =
            -Eigen::Vector3d(centre.x(), centre.y(), 0).normalized();  // back to the lidar
        // The detections' covariances there (PSD: congruent to a mean of PSD matrices), the
        // same for every turn of the board.
        const Eigen::Matrix3d cc =
            Denormalise(shared.camera_centre, BasisAlong(cam), CameraCentreScale(cam.norm()));
        const Eigen::Matrix3d cl =
            Denormalise(shared.lidar_centre, BasisAlong(centre), LidarCentreScale(d));
        const Eigen::Matrix3d nc =
            Denormalise(shared.camera_normal, BasisAlong(cam), NormalScale(cam.norm()));
        const Eigen::Matrix3d nl =
            Denormalise(shared.lidar_normal, BasisAlong(centre), NormalScale(d));
        for (double yaw : kYawsDeg)
          for (double pitch : kPitchesDeg) {
            const Eigen::Vector3d turned =
                Eigen::AngleAxisd(yaw * kDeg, Eigen::Vector3d::UnitZ()) * facing;
            const Eigen::Vector3d normal =
                std::cos(pitch * kDeg) * turned + std::sin(pitch * kDeg) * Eigen::Vector3d::UnitZ();
            if (std::abs(normal.dot(centre.normalized())) < cos_view ||
                std::abs((R * normal).dot(cam.normalized())) < cos_view)
              continue;
            if (!CircleInImage(T, centre, normal, std::max(radius, outline_radius), k)) continue;
            const Mat6 added = info + CircleInformation(T, centre, normal, cc, cl, nc, nl);
            Eigen::FullPivLU<Mat6> after(added);
            if (!after.isInvertible()) continue;
            const Mat6 post = after.inverse() + rest;
            const double worst = post.diagonal().tail<3>().cwiseMax(0.0).cwiseSqrt().maxCoeff();
            if (!(worst < best.sigma_after)) continue;
            best.sigma_after = worst;
            best.centre = centre;
            best.distance = d;
            best.bearing = az * kDeg;
            best.height = centre.z();
            best.yaw = yaw * kDeg;
            best.pitch = pitch * kDeg;
          }
      }
    }
  }
  if (!std::isfinite(best.sigma_after)) return std::nullopt;
  return best;
}

}  // namespace ringcal::extrinsic
