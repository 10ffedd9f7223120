#include "camera/projection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace ringcal {

namespace {
cv::Mat CameraMatrix(const Intrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}
cv::Mat Distortion(const Intrinsics& k) {
  if (k.distortion.empty()) return cv::Mat();
  return cv::Mat(1, static_cast<int>(k.distortion.size()), CV_64F,
                 const_cast<double*>(k.distortion.data()))
      .clone();
}
}  // namespace

Eigen::Vector2d ProjectPoint(const Intrinsics& k, const Eigen::Vector3d& p) {
  if (!k.HasDistortion()) return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
  return ProjectPoints(k, {p})[0];
}

std::vector<Eigen::Vector2d> ProjectPoints(const Intrinsics& k,
                                           const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  if (points.empty()) return out;  // cv::projectPoints throws on an empty input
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

std::vector<Eigen::Vector2d> UndistortPixels(const Intrinsics& k,
                                             const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(pixels.size());
  if (pixels.empty()) return out;
  if (!k.HasDistortion()) {
    for (const Eigen::Vector2d& q : pixels)
      out.emplace_back((q.x() - k.cx) / k.fx, (q.y() - k.cy) / k.fy);
    return out;
  }
  std::vector<cv::Point2d> in, norm;
  in.reserve(pixels.size());
  for (const Eigen::Vector2d& q : pixels) in.emplace_back(q.x(), q.y());
  cv::undistortPoints(in, norm, CameraMatrix(k), Distortion(k), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  for (const cv::Point2d& n : norm) out.emplace_back(n.x, n.y);
  return out;
}

double ViewRadius(const Intrinsics& k, int width, int height) {
  // The radial part of OpenCV's model, r (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + ...); the
  // tangential terms are left to the 10 % margin.
  const std::vector<double>& d = k.distortion;
  auto coefficient = [&](size_t i) { return i < d.size() ? d[i] : 0.0; };
  auto distorted = [&](double r) {
    const double r2 = r * r;
    const double up = 1 + r2 * (coefficient(0) + r2 * (coefficient(1) + r2 * coefficient(4)));
    const double down = 1 + r2 * (coefficient(5) + r2 * (coefficient(6) + r2 * coefficient(7)));
    return r * up / down;
  };
  // Where the model stops growing, searched out to r = 10 (84 deg off the axis).
  const double far = 10;
  const int steps = 2000;
  double turn = far, previous = 0;
  for (int i = 1; i <= steps; ++i) {
    const double rd = distorted(far * i / steps);
    if (!(rd > previous)) {
      turn = far * (i - 1) / steps;
      break;
    }
    previous = rd;
  }
  // The corners' undistorted radius, by bisection on the growing part (a corner the model cannot
  // reach takes all of it).
  double corner = 0;
  for (const Eigen::Vector2d& px : std::vector<Eigen::Vector2d>{
           {-0.5, -0.5}, {width - 0.5, -0.5}, {-0.5, height - 0.5}, {width - 0.5, height - 0.5}}) {
    const double rd = std::hypot((px.x() - k.cx) / k.fx, (px.y() - k.cy) / k.fy);
    double lo = 0, hi = turn;
    if (rd < distorted(turn))
      for (int i = 0; i < 60; ++i) (distorted(0.5 * (lo + hi)) < rd ? lo : hi) = 0.5 * (lo + hi);
    corner = std::max(corner, hi);
  }
  return std::min(1.1 * corner, turn);
}

}  // namespace ringcal
