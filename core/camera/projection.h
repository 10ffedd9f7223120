// Pinhole projection with OpenCV's lens distortion model, and its inverse (pixel -> ray).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "camera/intrinsics.h"

namespace ringcal {

// Pixel of a camera-frame point (z > 0), distortion included.
Eigen::Vector2d ProjectPoint(const Intrinsics& k, const Eigen::Vector3d& p_camera);
std::vector<Eigen::Vector2d> ProjectPoints(const Intrinsics& k,
                                           const std::vector<Eigen::Vector3d>& p_camera);

// How far from the optical axis, in undistorted normalised coordinates (x/z, y/z), points can be
// drawn into a width x height image: 10 % beyond its corners, and not past the radius where the
// lens model's radial distortion stops growing. Beyond that OpenCV's distortion polynomial folds
// points back (with k1 = -0.25 alone, a point 64 deg off the axis lands inside the image).
double ViewRadius(const Intrinsics& k, int width, int height);

// Whether a camera-frame point is at least min_z ahead and within view_radius (ViewRadius).
inline bool InView(const Eigen::Vector3d& p, double view_radius, double min_z) {
  return p.z() >= min_z &&
         p.x() * p.x() + p.y() * p.y() <= view_radius * view_radius * p.z() * p.z();
}

// Undistorted normalised image coordinates (x/z, y/z) of pixels.
std::vector<Eigen::Vector2d> UndistortPixels(const Intrinsics& k,
                                             const std::vector<Eigen::Vector2d>& pixels);

}  // namespace ringcal
