// A camera for the simulator: the scene rendered by supersampled ray casting (anti-aliased
// edges), with lens distortion, optical blur and intensity noise.
#pragma once

#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "camera/intrinsics.h"
#include "sim/scene.h"

namespace ringcal::sim {

struct CameraRenderOptions {
  int supersampling = 4;  // rays per pixel along each axis (4 -> 16 rays a pixel)
  // Pixels whose rays disagree (an edge crosses them) are cast again at this rate along each
  // axis: a 4x4 grid alone pins a ring's edge to 1/16 coverage steps, which showed as a 0.5 %
  // error of the focal lengths estimated from the ring. 0 = off.
  int edge_supersampling = 16;
  double blur_sigma_px = 0.6;  // optical blur, Gaussian sigma in pixels (0 = none)
  double noise_levels = 2.0;   // intensity noise, 1-sigma in grey levels
  // Grey levels of the surfaces.
  double board = 225, ring = 25, wall = 115, ground = 90, sky = 160;
  bool Check(std::string* why) const;
};

class CameraRenderer {
 public:
  // Precomputes the ray of every sub-pixel sample (with distortion, once per camera).
  CameraRenderer(const Intrinsics& intrinsics, const CameraRenderOptions& options);

  // 8-bit grey image of the scene seen from a camera at T_camera_lidar.
  cv::Mat Render(const Scene& scene, const Rigid3& T_camera_lidar, std::mt19937_64& rng) const;
  // The noise-free, blur-free coverage image (doubles), for tests.
  cv::Mat RenderIdeal(const Scene& scene, const Rigid3& T_camera_lidar) const;

  // Adds blur and noise to an ideal rendering and quantises it to 8 bits.
  cv::Mat Finish(const cv::Mat& ideal, std::mt19937_64& rng) const;

 private:
  template <typename Shade>
  double EdgePixel(const SceneInFrame& world, int u, int v, const Shade& shade) const;

  Intrinsics k_;
  CameraRenderOptions options_;
  std::vector<Eigen::Vector3f> rays_;  // only with distortion: per sub-sample, row-major
};

}  // namespace ringcal::sim
