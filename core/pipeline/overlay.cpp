#include "pipeline/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "camera/projection.h"
#include "extrinsic/pose_pair.h"
#include "io/image_io.h"
#include "io/scan_io.h"

namespace ringcal::pipeline {

namespace {

// m: an outline with a point nearer the camera's plane than this (or behind it: a transform far
// off) is not drawn; a projection there would throw the outline across the picture.
constexpr double kMinDrawnDepthM = 0.05;
// m: lidar points and box edges nearer the camera than this are not drawn: the camera's own
// housing and the sensor rig, not the scene.
constexpr double kMinDrawnRangeM = 0.3;
// Without a range scale given, the colours span the drawn points' ranges less this share at each
// end (2 %: a stray far return does not squeeze the scene into one colour).
constexpr size_t kRangeClipDivisor = 50;
// m: the colours' span when every drawn point lies at one range (a flat wall facing the lidar).
constexpr double kFallbackRangeSpanM = 1;

// The range colours' key, at the picture's bottom left: the scale as a bar between its two ends
// in metres, on a dark backing so that it reads over any image. Sized to the picture.
void DrawRangeLegend(cv::Mat& out, const cv::Mat& lut, double lo, double hi) {
  const double unit = std::max(1.0, out.cols / 640.0);  // the sizes below are for 640 px
  const int bar_w = static_cast<int>(120 * unit), bar_h = static_cast<int>(8 * unit);
  const double font = 0.4 * unit;
  const int thick = std::max(1, static_cast<int>(unit));
  char low[32], high[32];
  std::snprintf(low, sizeof low, "%.1f m", lo);
  std::snprintf(high, sizeof high, "%.1f m", hi);
  int base = 0;
  const cv::Size lo_size = cv::getTextSize(low, cv::FONT_HERSHEY_SIMPLEX, font, thick, &base);
  const cv::Size hi_size = cv::getTextSize(high, cv::FONT_HERSHEY_SIMPLEX, font, thick, &base);
  const int pad = static_cast<int>(4 * unit);
  const int w = lo_size.width + bar_w + hi_size.width + 4 * pad;
  const int h = std::max({bar_h, lo_size.height, hi_size.height}) + 2 * pad;
  if (w + 2 * pad > out.cols || h + 2 * pad > out.rows) return;
  const cv::Rect box(pad, out.rows - h - pad, w, h);
  cv::Mat backing = out(box);
  backing.convertTo(backing, -1, 0.35, 0);  // darkened, not hidden
  const int mid = box.y + h / 2;
  cv::putText(out, low, cv::Point(box.x + pad, mid + lo_size.height / 2), cv::FONT_HERSHEY_SIMPLEX,
              font, cv::Scalar(255, 255, 255), thick, cv::LINE_AA);
  const int bar_x = box.x + 2 * pad + lo_size.width;
  for (int x = 0; x < bar_w; ++x) {
    const cv::Vec3b c = lut.at<cv::Vec3b>(0, x * 255 / std::max(1, bar_w - 1));
    cv::line(out, cv::Point(bar_x + x, mid - bar_h / 2), cv::Point(bar_x + x, mid + bar_h / 2),
             cv::Scalar(c[0], c[1], c[2]));
  }
  cv::putText(out, high, cv::Point(bar_x + bar_w + pad, mid + hi_size.height / 2),
              cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(255, 255, 255), thick, cv::LINE_AA);
}

std::vector<cv::Point> Polyline(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<cv::Point> out;
  for (const auto& p : pts) out.emplace_back(cvRound(p.x()), cvRound(p.y()));
  return out;
}

const cv::Scalar kRegionColour(255, 110, 170);  // violet (BGR), as in the workbench

// A dashed segment from a to b: dashes of 8 pixels, gaps of 6.
void DashedLine(cv::Mat& out, const cv::Point2d& a, const cv::Point2d& b) {
  const double length = cv::norm(b - a);
  for (double s = 0; s < length; s += 14) {
    const double e = std::min(s + 8, length);
    cv::line(out, a + (b - a) * (s / length), a + (b - a) * (e / length), kRegionColour, 2,
             cv::LINE_AA);
  }
}

}  // namespace

std::vector<Eigen::Vector2d> EllipseInImage(const Ellipse& e, const Intrinsics& k,
                                            const std::optional<PinholeView>& view, int count) {
  std::vector<Eigen::Vector3d> rays;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d ideal = e.PointAt(2 * M_PI * i / count);
    rays.push_back(
        view ? ViewRay(*view, ideal)
             : Eigen::Vector3d((ideal.x() - k.cx) / k.fx, (ideal.y() - k.cy) / k.fy, 1.0));
  }
  return ProjectPoints(k, rays);
}

std::vector<Eigen::Vector2d> LidarCircleInImage(const lidar::LidarDetection& lidar, const Rigid3& T,
                                                const Intrinsics& k, double hole_radius,
                                                int count) {
  const extrinsic::Circle3 c{T * lidar.centre, T.rotation() * lidar.normal, hole_radius};
  const std::vector<Eigen::Vector3d> circle = extrinsic::SampleCircle(c, count);
  // Part of it behind the camera (a transform far off): nothing a closed outline could show.
  for (const Eigen::Vector3d& p : circle)
    if (!(p.z() > kMinDrawnDepthM)) return {};
  return ProjectPoints(k, circle);
}

std::vector<Eigen::Vector2d> OutlineInImage(const std::array<Eigen::Vector3d, 4>& corners,
                                            const Intrinsics& k, int per_side) {
  std::vector<Eigen::Vector3d> outline;
  for (size_t i = 0; i < corners.size(); ++i)
    for (int s = 0; s < per_side; ++s) {
      const Eigen::Vector3d p =
          corners[i] + (corners[(i + 1) % corners.size()] - corners[i]) * (s / double(per_side));
      if (!(p.z() > kMinDrawnDepthM)) return {};
      outline.push_back(p);
    }
  return ProjectPoints(k, outline);
}

std::vector<Eigen::Vector2d> LidarRectangleInImage(const PoseState& pose, const Rigid3& T,
                                                   const Intrinsics& k) {
  if (pose.board_choice < 0) return {};
  const lidar::RectangleFit& r =
      pose.board_candidates[static_cast<size_t>(pose.board_choice)].rectangle;
  if (!r.usable) return {};
  std::array<Eigen::Vector3d, 4> corners;
  for (size_t i = 0; i < corners.size(); ++i) corners[i] = T * r.corners[i];
  return OutlineInImage(corners, k);
}

cv::Mat DrawOverlay(const cv::Mat& image, const std::vector<Scan>& scans, const Rigid3& T,
                    const Intrinsics& k, const PoseState* detection, double hole_radius,
                    const OverlayOptions& o) {
  cv::Mat out = image.channels() == 3 ? image.clone() : cv::Mat();
  if (out.empty()) cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  const double view = ViewAngle(k, out.cols, out.rows);
  std::vector<Eigen::Vector3d> cam;
  std::vector<double> ranges;
  for (const Scan& s : scans)
    for (const ScanPoint& p : s.points) {
      const Eigen::Vector3d l(p.x, p.y, p.z);
      const Eigen::Vector3d c = T * l;
      if (!InView(c, view, kMinDrawnRangeM)) continue;
      cam.push_back(c);
      ranges.push_back(l.norm());
    }
  double lo = o.min_range, hi = o.max_range;
  if (!(hi > lo) && !ranges.empty()) {
    std::vector<double> sorted = ranges;
    std::sort(sorted.begin(), sorted.end());
    lo = sorted[sorted.size() / kRangeClipDivisor];
    hi = sorted[sorted.size() - 1 - sorted.size() / kRangeClipDivisor];
    if (!(hi > lo)) hi = lo + kFallbackRangeSpanM;
  }
  cv::Mat layer = out.clone();
  // The colour scale once: 256 turbo colours.
  cv::Mat ramp(1, 256, CV_8UC1), lut;
  for (int i = 0; i < 256; ++i) ramp.at<uint8_t>(0, i) = static_cast<uint8_t>(i);
  cv::applyColorMap(ramp, lut, cv::COLORMAP_TURBO);
  const std::vector<Eigen::Vector2d> px = ProjectPoints(k, cam);
  for (size_t i = 0; i < px.size(); ++i) {
    if (px[i].x() < 0 || px[i].y() < 0 || px[i].x() >= out.cols || px[i].y() >= out.rows) continue;
    const int level = static_cast<int>(255.0 * std::clamp((ranges[i] - lo) / (hi - lo), 0.0, 1.0));
    const cv::Vec3b c = lut.at<cv::Vec3b>(0, level);
    cv::circle(layer, cv::Point(cvRound(px[i].x()), cvRound(px[i].y())), o.point_radius,
               cv::Scalar(c[0], c[1], c[2]), cv::FILLED, cv::LINE_AA);
  }
  cv::addWeighted(layer, o.opacity, out, 1.0 - o.opacity, 0.0, out);
  if (o.legend && !ranges.empty()) DrawRangeLegend(out, lut, lo, hi);
  const cv::Scalar camera_colour(60, 220, 60), lidar_colour(255, 60, 255);
  if (detection && detection->board_camera.usable) {
    cv::polylines(out, Polyline(OutlineInImage(detection->board_camera.outline, k)), true,
                  camera_colour, 1, cv::LINE_AA);
    for (const Eigen::Vector2d& c : detection->board_camera.corners)
      cv::circle(out, cv::Point(cvRound(c.x()), cvRound(c.y())), 3, camera_colour, 1, cv::LINE_AA);
  } else if (detection && detection->camera.usable) {
    for (const Ellipse* e : {&detection->camera.outer, &detection->camera.inner})
      cv::polylines(out, Polyline(EllipseInImage(*e, k, detection->camera.view)), true,
                    camera_colour, 1, cv::LINE_AA);
  }
  if (detection && detection->lidar.usable && detection->board_choice >= 0) {
    const auto outline = LidarRectangleInImage(*detection, T, k);
    if (!outline.empty()) cv::polylines(out, Polyline(outline), true, lidar_colour, 1, cv::LINE_AA);
  } else if (detection && detection->lidar.usable) {
    const auto circle = LidarCircleInImage(detection->lidar, T, k, hole_radius);
    if (!circle.empty()) cv::polylines(out, Polyline(circle), true, lidar_colour, 1, cv::LINE_AA);
  }
  return out;
}

void DrawRegions(cv::Mat& out, const std::optional<ImageRoi>& roi,
                 const std::optional<LidarBox>& box, const Rigid3& T, const Intrinsics& k) {
  if (roi) {
    // Just outside the rectangle, as the workbench draws it, so its edge pixels stay visible.
    const cv::Point2d tl(roi->x - 1, roi->y - 1), br(roi->x + roi->width, roi->y + roi->height);
    const cv::Point2d tr(br.x, tl.y), bl(tl.x, br.y);
    DashedLine(out, tl, tr);
    DashedLine(out, tr, br);
    DashedLine(out, br, bl);
    DashedLine(out, bl, tl);
  }
  if (!box) return;
  const double view = ViewAngle(k, out.cols, out.rows);
  // Each edge joins two corners that differ on one axis; sampled so that the lens's distortion
  // bends it as it bends the scene.
  for (int corner = 0; corner < 8; ++corner)
    for (int axis = 0; axis < 3; ++axis) {
      if (corner & (1 << axis)) continue;
      Eigen::Vector3d from, to;
      for (int i = 0; i < 3; ++i) {
        from(i) = (corner & (1 << i)) ? box->max[i] : box->min[i];
        to(i) = i == axis ? box->max[i] : from(i);
      }
      std::vector<Eigen::Vector3d> run;
      auto flush = [&] {
        if (run.size() > 1)
          cv::polylines(out, Polyline(ProjectPoints(k, run)), false, kRegionColour, 1, cv::LINE_AA);
        run.clear();
      };
      for (int s = 0; s <= 64; ++s) {
        const Eigen::Vector3d c = T * (from + (to - from) * (s / 64.0));
        if (!InView(c, view, kMinDrawnRangeM))
          flush();
        else
          run.push_back(c);
      }
      flush();
    }
}

StatusOr<cv::Mat> PoseOverlay(const Dataset& dataset, const PoseEntry& entry,
                              const PoseState* detection, const Rigid3& T, const Intrinsics& k,
                              const OverlayOptions& options) {
  auto image = ReadImage(dataset.Resolve(entry.image), ImageColor::kColor);
  if (!image) return image.status();
  std::vector<Scan> scans;
  for (const std::string& s : entry.scans) {
    auto scan = ReadScan(dataset.Resolve(s));
    if (scan) scans.push_back(std::move(*scan));
  }
  cv::Mat out = DrawOverlay(*image, scans, T, k, detection, dataset.target.inner_radius, options);
  DrawRegions(out, entry.image_roi, dataset.LidarRoiOf(entry), T, k);
  return out;
}

}  // namespace ringcal::pipeline
