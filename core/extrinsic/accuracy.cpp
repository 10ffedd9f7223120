#include "extrinsic/accuracy.h"

#include <algorithm>
#include <cmath>

#include "camera/projection.h"
#include "geometry/rotation.h"

namespace ringcal::extrinsic {

namespace {

// The projection's numeric Jacobian steps this share of the point's distance (1 mm at 1 km):
// far inside the lens's smooth range, far above the round-off.
constexpr double kJacobianStepShare = 1e-6;

// The field of view is sampled on this many pixels a side, from 10 % to 90 % of the image: the
// part of it where users look at overlays (the corners of a fisheye reach rays the lens model
// hardly holds).
constexpr int kGridSide = 5;
constexpr double kGridInset = 0.1;

std::vector<Eigen::Vector3d> FieldRays(const Intrinsics& k) {
  const double w = k.image_width > 0 ? k.image_width : 2 * k.cx;
  const double h = k.image_height > 0 ? k.image_height : 2 * k.cy;
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < kGridSide; ++i)
    for (int j = 0; j < kGridSide; ++j) {
      const double a = kGridInset + (1 - 2 * kGridInset) * i / (kGridSide - 1);
      const double b = kGridInset + (1 - 2 * kGridInset) * j / (kGridSide - 1);
      pixels.emplace_back(a * w, b * h);
    }
  std::vector<Eigen::Vector3d> rays;
  for (const Eigen::Vector3d& r : PixelRays(k, pixels))
    if (r.squaredNorm() > 0.5) rays.push_back(r);
  return rays;
}

// d(pixel)/d(point) of the lens model at camera-frame point p, by central differences.
Eigen::Matrix<double, 2, 3> ProjectionJacobian(const Intrinsics& k, const Eigen::Vector3d& p) {
  Eigen::Matrix<double, 2, 3> j;
  const double step = kJacobianStepShare * std::max(1.0, p.norm());
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d plus = p, minus = p;
    plus(a) += step;
    minus(a) -= step;
    j.col(a) = (ProjectPoint(k, plus) - ProjectPoint(k, minus)) / (2 * step);
  }
  return j;
}

}  // namespace

std::vector<RangeAccuracy> RangeMisplacement(const Rigid3& T,
                                             const Eigen::Matrix<double, 6, 6>& cov,
                                             const Intrinsics& k) {
  const std::vector<Eigen::Vector3d> rays = FieldRays(k);
  std::vector<RangeAccuracy> out;
  if (rays.empty()) return out;
  const Eigen::Matrix3d R = T.RotationMatrix();
  const Eigen::Vector3d& t = T.translation();
  for (double range : kAccuracyRanges) {
    double image2 = 0, ray2 = 0;
    int n = 0;
    for (const Eigen::Vector3d& d : rays) {
      const Eigen::Vector3d p = range * d;                // camera frame
      const Eigen::Vector3d q = R.transpose() * (p - t);  // the same point, lidar frame
      // A lidar point q drawn with the result lands at R exp([w]x) q + t + dt ~ p - R [q]x w + dt.
      Eigen::Matrix<double, 3, 6> jp;
      jp << -R * Skew(q), Eigen::Matrix3d::Identity();
      const Eigen::Matrix<double, 2, 6> jpx = ProjectionJacobian(k, p) * jp;
      const double px2 = (jpx * cov * jpx.transpose()).trace();
      // The camera ray's point p taken into the lidar frame moves by [q]x w - R^T dt; along the
      // ray it only slides, across it the ray is misplaced.
      Eigen::Matrix<double, 3, 6> jq;
      jq << Skew(q), -R.transpose();
      const Eigen::Vector3d u = R.transpose() * d;
      const Eigen::Matrix<double, 3, 6> across =
          (Eigen::Matrix3d::Identity() - u * u.transpose()) * jq;
      const double m2 = (across * cov * across.transpose()).trace();
      if (!std::isfinite(px2) || !std::isfinite(m2)) continue;
      image2 += px2;
      ray2 += m2;
      ++n;
    }
    if (n == 0) continue;
    out.push_back(
        {range, std::sqrt(std::max(0.0, image2 / n)), std::sqrt(std::max(0.0, ray2 / n))});
  }
  return out;
}

Accuracy PredictionAccuracy(const std::vector<Prediction>& predictions, const Intrinsics* k) {
  Accuracy a;
  double sum2 = 0, px2 = 0;
  int px_n = 0;
  for (const Prediction& p : predictions) {
    const double e2 = (p.predicted - p.measured).squaredNorm();
    if (!std::isfinite(e2)) continue;
    sum2 += e2;
    ++a.predicted_poses;
    if (!k) continue;
    const double d2 = (ProjectPoint(*k, p.predicted) - ProjectPoint(*k, p.measured)).squaredNorm();
    if (!std::isfinite(d2)) continue;
    px2 += d2;
    ++px_n;
  }
  if (a.predicted_poses > 0) a.prediction_rms = std::sqrt(sum2 / a.predicted_poses);
  if (px_n > 0) a.prediction_px_rms = std::sqrt(px2 / px_n);
  return a;
}

}  // namespace ringcal::extrinsic
