// Projection through the lens model (pinhole with OpenCV's distortion, or fisheye), its inverse
// (pixel -> ray), and how far off the axis a camera's image reaches.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "camera/intrinsics.h"

namespace ringcal {

// Pixel of a camera-frame point, distortion included: a pinhole takes points ahead (z > 0); a
// fisheye takes any point but those on the axis behind, at its angle off the axis.
Eigen::Vector2d ProjectPoint(const Intrinsics& k, const Eigen::Vector3d& p_camera);
std::vector<Eigen::Vector2d> ProjectPoints(const Intrinsics& k,
                                           const std::vector<Eigen::Vector3d>& p_camera);

// Unit rays (camera frame) of pixels. Zero where the lens model gives no ray: a fisheye pixel
// farther from the principal point than its polynomial ever reaches.
std::vector<Eigen::Vector3d> PixelRays(const Intrinsics& k,
                                       const std::vector<Eigen::Vector2d>& pixels);

// Undistorted normalised image coordinates (x/z, y/z) of pixels: the pinhole's plane; for a
// fisheye meaningful only within 90 deg of the axis.
std::vector<Eigen::Vector2d> UndistortPixels(const Intrinsics& k,
                                             const std::vector<Eigen::Vector2d>& pixels);

// How far off the optical axis (rad) points can be drawn into a width x height image: 10 % beyond
// its corners, and not past the angle where the lens model's radial distortion stops growing.
// Beyond that the model folds points back (with k1 = -0.25 alone, a point 64 deg off the axis
// lands inside the image).
double ViewAngle(const Intrinsics& k, int width, int height);

// Whether a camera-frame point is at least min_range away and within view_angle of the axis.
inline bool InView(const Eigen::Vector3d& p, double view_angle, double min_range) {
  const double range = p.norm();
  return range >= min_range && p.z() >= range * std::cos(view_angle);
}

// The fisheye's radial map theta -> theta_d (focal units) and the angle where it stops growing
// (searched out to pi).
double FisheyeRadius(const Intrinsics& k, double theta);
double FisheyeTurn(const Intrinsics& k);

}  // namespace ringcal
