#include "camera/pinhole_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "camera/projection.h"

namespace ringcal {

namespace {
// Half the view's side, in ring radii (image pixels): the ring with room for the edge search and
// the segmentation's dark surround; and the largest side, pixels (a huge ring is refused later by
// the segmentation's own size checks, not by a memory bomb here).
constexpr double kHalfSideInRadii = 1.8;
constexpr int kMarginPx = 16;
constexpr int kMaxSidePx = 2048;
// Step for the lens's local scale by finite differences, rad.
constexpr double kScaleStep = 1e-4;
}  // namespace

Eigen::Vector3d ViewRay(const PinholeView& v, const Eigen::Vector2d& px) {
  const Intrinsics& p = v.pinhole;
  return v.R_view_camera.transpose() *
         Eigen::Vector3d((px.x() - p.cx) / p.fx, (px.y() - p.cy) / p.fy, 1.0);
}

PinholeView ViewToward(const Intrinsics& lens, const Eigen::Vector2d& centre_px, double radius_px) {
  PinholeView v;
  Eigen::Vector3d axis = PixelRays(lens, {centre_px})[0];
  if (axis.isZero()) axis = Eigen::Vector3d::UnitZ();
  v.R_view_camera =
      Eigen::Quaterniond::FromTwoVectors(axis, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The lens's scales at that angle off its axis, pixels per radian: along the radius and
  // across it (the fisheye's radial map's slope, and its value over sin(theta)).
  const double f = std::sqrt(lens.fx * lens.fy);
  const double theta = std::acos(std::clamp(axis.z(), -1.0, 1.0));
  double radial = f, tangential = f;
  if (lens.lens == LensModel::kFisheye) {
    radial =
        f * (FisheyeRadius(lens, theta + kScaleStep) - FisheyeRadius(lens, theta)) / kScaleStep;
    tangential = theta > kScaleStep ? f * FisheyeRadius(lens, theta) / std::sin(theta) : radial;
  }
  const double scale = std::sqrt(std::max(radial, 1e-6) * std::max(tangential, 1e-6));
  const double stretch = scale / std::max(std::min(radial, tangential), 1e-6);
  const int half = static_cast<int>(std::min<double>(
      kMaxSidePx / 2, std::ceil(kHalfSideInRadii * radius_px * stretch) + kMarginPx));
  v.pinhole.fx = v.pinhole.fy = scale;
  v.pinhole.cx = v.pinhole.cy = half - 0.5;
  v.pinhole.image_width = v.pinhole.image_height = 2 * half;
  return v;
}

cv::Mat ResampleView(const cv::Mat& gray, const Intrinsics& lens, const PinholeView& v) {
  const int w = v.pinhole.image_width, h = v.pinhole.image_height;
  cv::Mat map_x(h, w, CV_32F), map_y(h, w, CV_32F);
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(static_cast<size_t>(w));
  for (int y = 0; y < h; ++y) {
    rays.clear();
    for (int x = 0; x < w; ++x) rays.push_back(ViewRay(v, Eigen::Vector2d(x, y)));
    const std::vector<Eigen::Vector2d> px = ProjectPoints(lens, rays);
    for (int x = 0; x < w; ++x) {
      map_x.at<float>(y, x) = static_cast<float>(px[static_cast<size_t>(x)].x());
      map_y.at<float>(y, x) = static_cast<float>(px[static_cast<size_t>(x)].y());
    }
  }
  cv::Mat out;
  cv::remap(gray, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

std::vector<Eigen::Vector2d> ViewToImage(const Intrinsics& lens, const PinholeView& v,
                                         const std::vector<Eigen::Vector2d>& view_px) {
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(view_px.size());
  for (const Eigen::Vector2d& q : view_px) rays.push_back(ViewRay(v, q));
  return ProjectPoints(lens, rays);
}

std::vector<Eigen::Vector2d> ImageToView(const Intrinsics& lens, const PinholeView& v,
                                         const std::vector<Eigen::Vector2d>& image_px) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(image_px.size());
  const Intrinsics& p = v.pinhole;
  for (const Eigen::Vector3d& ray : PixelRays(lens, image_px)) {
    const Eigen::Vector3d r = v.R_view_camera * ray;
    if (!(r.z() > 0)) continue;  // no ray, or none the view sees
    out.emplace_back(p.fx * r.x() / r.z() + p.cx, p.fy * r.y() / r.z() + p.cy);
  }
  return out;
}

EdgeGuide GuideInImage(const Intrinsics& lens, const PinholeView& v, const Ellipse& e,
                       int samples) {
  // Each sample with its two neighbours a small step along the ellipse: the curve's tangent and
  // curvature by central differences.
  constexpr double kStep = 1e-3;  // rad of the ellipse's parameter
  std::vector<Eigen::Vector2d> view_px;
  for (int k = 0; k < samples; ++k) {
    const double phi = 2 * M_PI * k / samples;
    for (double d : {-kStep, 0.0, kStep}) view_px.push_back(e.PointAt(phi + d));
  }
  view_px.push_back(e.centre);
  const std::vector<Eigen::Vector2d> px = ViewToImage(lens, v, view_px);
  const Eigen::Vector2d centre = px.back();
  EdgeGuide g;
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector2d &a = px[3 * k], &q = px[3 * k + 1], &b = px[3 * k + 2];
    const Eigen::Vector2d d1 = (b - a) / (2 * kStep), d2 = (b - 2 * q + a) / (kStep * kStep);
    Eigen::Vector2d normal(d1.y(), -d1.x());
    normal.normalize();
    if (normal.dot(q - centre) < 0) normal = -normal;  // outward
    g.points.push_back(q);
    g.normals.push_back(normal);
    g.curvatures.push_back(std::abs(d1.x() * d2.y() - d1.y() * d2.x()) / std::pow(d1.norm(), 3));
  }
  return g;
}

}  // namespace ringcal
