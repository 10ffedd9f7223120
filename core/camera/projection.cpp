#include "camera/projection.h"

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

}  // namespace ringcal
