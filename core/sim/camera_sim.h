// A camera for the simulator: the scene rendered by supersampled ray casting (anti-aliased
// edges), through the lens model (a pinhole's distortion, a fisheye), optical blur and intensity
// noise.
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
  // A fisheye's field of view, deg: no light beyond half of it off the axis (the dark border
  // around its image circle). 0: as far as the lens model reaches.
  double field_of_view_deg = 0;
  // Grey levels of the surfaces (a chessboard's black squares are the ring's).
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

  // Rays of sub-pixel samples (unit for a fisheye, on z = 1 for a pinhole); zero where no light
  // comes (outside the field of view).
  std::vector<Eigen::Vector3d> Rays(const std::vector<Eigen::Vector2d>& pixels) const;
  // Those of image row v's supersampling x width x supersampling samples, row-major.
  std::vector<Eigen::Vector3f> RowRays(int v) const;

  Intrinsics k_;
  CameraRenderOptions options_;
  std::vector<Eigen::Vector3f> rays_;  // a distorting pinhole's: per sub-sample, row-major
};

}  // namespace ringcal::sim
