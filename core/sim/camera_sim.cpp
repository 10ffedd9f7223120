#include "sim/camera_sim.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "camera/projection.h"

namespace ringcal::sim {

namespace {

// Rays per pixel along each axis, bounded for the render's work: at most 16 (256 rays for every
// pixel), and at most 64 where an edge crosses a pixel (4096 rays for each such pixel).
constexpr int kMaxSupersampling = 16, kMaxEdgeSupersampling = 64;

}  // namespace

bool CameraRenderOptions::Check(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (supersampling < 1 || supersampling > kMaxSupersampling)
    return fail("supersampling must be 1 to " + std::to_string(kMaxSupersampling));
  if (edge_supersampling < 0 || edge_supersampling > kMaxEdgeSupersampling)
    return fail("edge supersampling must be 0 to " + std::to_string(kMaxEdgeSupersampling));
  if (!(blur_sigma_px >= 0)) return fail("the blur must not be negative");
  if (!(noise_levels >= 0)) return fail("the image noise must not be negative");
  if (!(field_of_view_deg >= 0 && field_of_view_deg <= 360))
    return fail("the field of view must be 0 to 360 deg");
  return true;
}

CameraRenderer::CameraRenderer(const Intrinsics& intrinsics, const CameraRenderOptions& options)
    : k_(intrinsics), options_(options) {
  // A pinhole's distortion is undone by iteration (cv::undistortPoints): once per camera. A
  // fisheye's rays are cheap to find and would take 12 bytes a sample: found row by row.
  if (!k_.HasDistortion() || k_.lens == LensModel::kFisheye) return;
  const int s = options_.supersampling;
  rays_.reserve(static_cast<size_t>(k_.image_width) * k_.image_height * s * s);
  for (int v = 0; v < k_.image_height; ++v) {
    const std::vector<Eigen::Vector3f> row = RowRays(v);
    rays_.insert(rays_.end(), row.begin(), row.end());
  }
}

std::vector<Eigen::Vector3f> CameraRenderer::RowRays(int v) const {
  const int s = options_.supersampling, w = k_.image_width;
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(static_cast<size_t>(w) * s * s);
  for (int i = 0; i < s; ++i)
    for (int u = 0; u < w; ++u)
      for (int j = 0; j < s; ++j)
        pixels.emplace_back(u + (j + 0.5) / s - 0.5, v + (i + 0.5) / s - 0.5);
  std::vector<Eigen::Vector3f> out;
  out.reserve(pixels.size());
  for (const Eigen::Vector3d& r : Rays(pixels)) out.push_back(r.cast<float>());
  return out;
}

std::vector<Eigen::Vector3d> CameraRenderer::Rays(const std::vector<Eigen::Vector2d>& px) const {
  std::vector<Eigen::Vector3d> rays;
  if (k_.lens == LensModel::kFisheye) {
    rays = PixelRays(k_, px);
  } else {  // on the plane z = 1, as the pinhole's rays have always been cast
    for (const Eigen::Vector2d& n : UndistortPixels(k_, px)) rays.emplace_back(n.x(), n.y(), 1.0);
  }
  // Outside a fisheye's field of view no light: the dark border of its image circle.
  if (options_.field_of_view_deg > 0) {
    const double cos_half = std::cos(0.5 * options_.field_of_view_deg * M_PI / 180);
    for (Eigen::Vector3d& r : rays)
      if (r.z() < cos_half * r.norm()) r.setZero();
  }
  return rays;
}

template <typename Shade>
double CameraRenderer::EdgePixel(const SceneInFrame& world, int u, int v,
                                 const Shade& shade) const {
  const int e = options_.edge_supersampling;
  std::vector<Eigen::Vector2d> px;
  px.reserve(static_cast<size_t>(e * e));
  for (int i = 0; i < e; ++i)
    for (int j = 0; j < e; ++j) px.emplace_back(u + (j + 0.5) / e - 0.5, v + (i + 0.5) / e - 0.5);
  double sum = 0;
  for (const Eigen::Vector3d& ray : Rays(px))
    sum +=
        ray.isZero() ? 0.0 : shade(world.Cast(Eigen::Vector3d::Zero(), ray.normalized()).surface);
  return sum / static_cast<double>(px.size());
}

cv::Mat CameraRenderer::RenderIdeal(const Scene& scene, const Rigid3& T_camera_lidar) const {
  const SceneInFrame world(scene, T_camera_lidar);
  const int w = k_.image_width, h = k_.image_height, s = options_.supersampling;
  cv::Mat out(h, w, CV_64F);
  auto shade = [&](Surface surface) {
    switch (surface) {
      case Surface::kBoard:
        return options_.board;
      case Surface::kRing:
      case Surface::kSquare:
        return options_.ring;
      case Surface::kWall:
        return options_.wall;
      case Surface::kGround:
        return options_.ground;
      case Surface::kNone:
        break;
    }
    return options_.sky;
  };
  const bool row_rays = k_.HasDistortion() && rays_.empty();
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      double* row = out.ptr<double>(v);
      const std::vector<Eigen::Vector3f> own =
          row_rays ? RowRays(v) : std::vector<Eigen::Vector3f>();
      for (int u = 0; u < w; ++u) {
        double sum = 0, lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < s; ++i) {
          for (int j = 0; j < s; ++j) {
            Eigen::Vector3d ray;
            if (row_rays) {
              ray = own[(static_cast<size_t>(i) * w + u) * s + j].cast<double>();
            } else if (rays_.empty()) {
              ray = {(u + (j + 0.5) / s - 0.5 - k_.cx) / k_.fx,
                     (v + (i + 0.5) / s - 0.5 - k_.cy) / k_.fy, 1.0};
            } else {
              ray = rays_[((static_cast<size_t>(v) * s + i) * w + u) * s + j].cast<double>();
            }
            const double value =
                ray.isZero() ? 0.0
                             : shade(world.Cast(Eigen::Vector3d::Zero(), ray.normalized()).surface);
            sum += value;
            lo = std::min(lo, value);
            hi = std::max(hi, value);
          }
        }
        row[u] = hi > lo && options_.edge_supersampling > s ? EdgePixel(world, u, v, shade)
                                                            : sum / (s * s);
      }
    }
  });
  return out;
}

cv::Mat CameraRenderer::Finish(const cv::Mat& ideal, std::mt19937_64& rng) const {
  cv::Mat blurred = ideal.clone();
  if (options_.blur_sigma_px > 0)
    cv::GaussianBlur(ideal, blurred, cv::Size(0, 0), options_.blur_sigma_px, options_.blur_sigma_px,
                     cv::BORDER_REPLICATE);
  std::normal_distribution<double> noise(0.0, 1.0);
  cv::Mat out(ideal.size(), CV_8UC1);
  for (int v = 0; v < out.rows; ++v) {
    const double* in = blurred.ptr<double>(v);
    uint8_t* o = out.ptr<uint8_t>(v);
    for (int u = 0; u < out.cols; ++u) {
      const double value = in[u] + options_.noise_levels * noise(rng);
      o[u] = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return out;
}

cv::Mat CameraRenderer::Render(const Scene& scene, const Rigid3& T_camera_lidar,
                               std::mt19937_64& rng) const {
  return Finish(RenderIdeal(scene, T_camera_lidar), rng);
}

}  // namespace ringcal::sim
