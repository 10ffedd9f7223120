#include "camera/projection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace ringcal {

namespace {

// Halvings of the bisection that inverts a lens's radial map: 64 take any interval below a
// double's precision.
constexpr int kBisections = 64;
// The fisheye's inverse by Newton: at most kNewtonIterations steps, until a step (rad) below
// kNewtonStep.
constexpr int kNewtonIterations = 20;
constexpr double kNewtonStep = 1e-15;
// OpenCV's undistortPoints iterates at most this often, until its change is below
// kUndistortEpsilon (normalised image units).
constexpr int kUndistortIterations = 50;
constexpr double kUndistortEpsilon = 1e-12;
// A pinhole's image plane ends at 90 deg; its map is searched out to this radius on the normalised
// plane (84 deg off the axis).
constexpr double kPinholeSearchRadius = 10.0;

cv::Mat CameraMatrix(const Intrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

cv::Mat Distortion(const Intrinsics& k) {
  if (k.distortion.empty()) return cv::Mat();
  return cv::Mat(1, static_cast<int>(k.distortion.size()), CV_64F,
                 const_cast<double*>(k.distortion.data()))
      .clone();
}

double Coefficient(const Intrinsics& k, size_t i) {
  return i < k.distortion.size() ? k.distortion[i] : 0.0;
}

// The radial part of OpenCV's pinhole model, r (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + ...)
// on the normalised plane; the tangential terms are left to ViewAngle's 10 % margin.
double PinholeRadius(const Intrinsics& k, double r) {
  const double r2 = r * r;
  const double up =
      1 + r2 * (Coefficient(k, 0) + r2 * (Coefficient(k, 1) + r2 * Coefficient(k, 4)));
  const double down =
      1 + r2 * (Coefficient(k, 5) + r2 * (Coefficient(k, 6) + r2 * Coefficient(k, 7)));
  return r * up / down;
}

// Where a radial map stops growing, searched in `steps` steps out to `far`.
template <typename Map>
double Turn(const Map& map, double far) {
  constexpr int kSteps = 4000;
  double previous = 0;
  for (int i = 1; i <= kSteps; ++i) {
    const double value = map(far * i / kSteps);
    if (!(value > previous)) return far * (i - 1) / kSteps;
    previous = value;
  }
  return far;
}

// The argument in [0, turn] at which the growing map reaches `value` (turn when it never does).
template <typename Map>
double Invert(const Map& map, double value, double turn) {
  if (!(value < map(turn))) return turn;
  double lo = 0, hi = turn;
  for (int i = 0; i < kBisections; ++i) (map(0.5 * (lo + hi)) < value ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

// theta with theta_d(theta) = value: Newton's method from theta = value (the equidistant answer),
// held on the growing part [0, turn]; bisection there if Newton does not settle. -1 when the
// polynomial never reaches the value.
double FisheyeTheta(const Intrinsics& k, double theta_d, double turn) {
  if (!(theta_d < FisheyeRadius(k, turn))) return -1;  // never reached
  double theta = std::min(theta_d, turn);
  for (int i = 0; i < kNewtonIterations; ++i) {
    const double t2 = theta * theta;
    const double f = FisheyeRadius(k, theta) - theta_d;
    const double df = 1 + t2 * (3 * Coefficient(k, 0) +
                                t2 * (5 * Coefficient(k, 1) +
                                      t2 * (7 * Coefficient(k, 2) + t2 * 9 * Coefficient(k, 3))));
    if (!(df > 0)) break;
    const double step = f / df;
    theta = std::clamp(theta - step, 0.0, turn);
    if (std::abs(step) < kNewtonStep) return theta;
  }
  // Newton left the growing part: bisection, which cannot.
  return Invert([&](double t) { return FisheyeRadius(k, t); }, theta_d, turn);
}

Eigen::Vector2d FisheyePixel(const Intrinsics& k, const Eigen::Vector3d& p) {
  const double r = std::hypot(p.x(), p.y());
  if (r == 0) return {k.cx, k.cy};
  const double scale = FisheyeRadius(k, std::atan2(r, p.z())) / r;
  return {k.fx * scale * p.x() + k.cx, k.fy * scale * p.y() + k.cy};
}

}  // namespace

double FisheyeRadius(const Intrinsics& k, double theta) {
  const double t2 = theta * theta;
  return theta *
         (1 + t2 * (Coefficient(k, 0) +
                    t2 * (Coefficient(k, 1) + t2 * (Coefficient(k, 2) + t2 * Coefficient(k, 3)))));
}

double FisheyeTurn(const Intrinsics& k) {
  return Turn([&](double t) { return FisheyeRadius(k, t); }, M_PI);
}

Eigen::Vector2d ProjectPoint(const Intrinsics& k, const Eigen::Vector3d& p) {
  if (k.lens == LensModel::kFisheye) return FisheyePixel(k, p);
  if (!k.HasDistortion()) return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
  return ProjectPoints(k, {p})[0];
}

std::vector<Eigen::Vector2d> ProjectPoints(const Intrinsics& k,
                                           const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  if (points.empty()) return out;  // cv::projectPoints throws on an empty input
  if (k.lens == LensModel::kFisheye) {
    for (const Eigen::Vector3d& p : points) out.push_back(FisheyePixel(k, p));
    return out;
  }
  if (!k.HasDistortion()) {
    for (const Eigen::Vector3d& p : points)
      out.emplace_back(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
    return out;
  }
  std::vector<cv::Point3d> in;
  in.reserve(points.size());
  for (const Eigen::Vector3d& p : points) in.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> px;
  cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrix(k), Distortion(k), px);
  for (const cv::Point2d& q : px) out.emplace_back(q.x, q.y);
  return out;
}

std::vector<Eigen::Vector3d> PixelRays(const Intrinsics& k,
                                       const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(pixels.size());
  if (k.lens == LensModel::kFisheye) {
    const double turn = FisheyeTurn(k);
    for (const Eigen::Vector2d& q : pixels) {
      const Eigen::Vector2d m((q.x() - k.cx) / k.fx, (q.y() - k.cy) / k.fy);
      const double theta_d = m.norm();
      const double theta = FisheyeTheta(k, theta_d, turn);
      if (theta < 0) {
        out.emplace_back(Eigen::Vector3d::Zero());
        continue;
      }
      const Eigen::Vector2d dir =
          theta_d > 0 ? Eigen::Vector2d(m / theta_d) : Eigen::Vector2d(0, 0);
      out.emplace_back(std::sin(theta) * dir.x(), std::sin(theta) * dir.y(), std::cos(theta));
    }
    return out;
  }
  for (const Eigen::Vector2d& n : UndistortPixels(k, pixels))
    out.push_back(Eigen::Vector3d(n.x(), n.y(), 1).normalized());
  return out;
}

std::vector<Eigen::Vector2d> UndistortPixels(const Intrinsics& k,
                                             const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(pixels.size());
  if (pixels.empty()) return out;
  if (k.lens == LensModel::kFisheye) {
    for (const Eigen::Vector3d& r : PixelRays(k, pixels))
      out.emplace_back(r.x() / r.z(), r.y() / r.z());
    return out;
  }
  if (!k.HasDistortion()) {
    for (const Eigen::Vector2d& q : pixels)
      out.emplace_back((q.x() - k.cx) / k.fx, (q.y() - k.cy) / k.fy);
    return out;
  }
  std::vector<cv::Point2d> in, norm;
  in.reserve(pixels.size());
  for (const Eigen::Vector2d& q : pixels) in.emplace_back(q.x(), q.y());
  cv::undistortPoints(in, norm, CameraMatrix(k), Distortion(k), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                       kUndistortIterations, kUndistortEpsilon));
  for (const cv::Point2d& n : norm) out.emplace_back(n.x, n.y);
  return out;
}

double ViewAngle(const Intrinsics& k, int width, int height) {
  // The radial map from the angle off the axis to the distorted radius (focal units), where it
  // stops growing, and the corners' angle on its growing part (a corner it cannot reach takes
  // all of it).
  const bool fisheye = k.lens == LensModel::kFisheye;
  auto radius = [&](double theta) {
    return fisheye ? FisheyeRadius(k, theta) : PinholeRadius(k, std::tan(theta));
  };
  const double turn = Turn(radius, fisheye ? M_PI : std::atan(kPinholeSearchRadius));
  double corner = 0;
  for (const Eigen::Vector2d& px : std::vector<Eigen::Vector2d>{
           {-0.5, -0.5}, {width - 0.5, -0.5}, {-0.5, height - 0.5}, {width - 0.5, height - 0.5}}) {
    const double rd = std::hypot((px.x() - k.cx) / k.fx, (px.y() - k.cy) / k.fy);
    corner = std::max(corner, Invert(radius, rd, turn));
  }
  // kBeyondCorners beyond the corners: on the pinhole's plane, as the image's own margin.
  constexpr double kBeyondCorners = 1.1;
  const double margin =
      fisheye ? kBeyondCorners * corner : std::atan(kBeyondCorners * std::tan(corner));
  return std::min({margin, turn, M_PI});
}

}  // namespace ringcal
