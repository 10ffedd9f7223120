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

// Undistorted normalised image coordinates (x/z, y/z) of pixels.
std::vector<Eigen::Vector2d> UndistortPixels(const Intrinsics& k,
                                             const std::vector<Eigen::Vector2d>& pixels);

}  // namespace ringcal
