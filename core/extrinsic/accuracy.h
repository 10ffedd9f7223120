// How accurate a calibration is, in terms its user can check without ground truth:
//  - its leave-one-out prediction error: each used pose's circle predicted by the transform
//    solved without that pose, against where the camera saw it (mm in 3D, pixels in the image);
//  - what its 1-sigma means where the calibration is used: how far a lidar point lands from where
//    it belongs when drawn into the image (px), and how far a camera pixel's ray lies from where
//    it belongs in the lidar frame (m, across the ray), at kAccuracyRanges.
// Both are first-order: the covariance propagated through the projection, the transform's small
// error a right perturbation (io/result.h's kCovarianceConvention).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "camera/intrinsics.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

// Ranges at which the 1-sigma is restated, m: a near obstacle, a car ahead, a vehicle two lanes
// off, the far end of a road scene.
inline constexpr std::array<double, 4> kAccuracyRanges = {5, 10, 20, 50};

struct RangeAccuracy {
  double range = 0;  // m, along the camera's rays
  // RMS over the image's field of view of the misplacement of a lidar point at that range,
  // projected into the image with the result (px): its 1-sigma radius.
  double image_px = 0;
  // The same of a camera pixel's ray at that range taken into the lidar frame, across the ray (m).
  double ray_m = 0;
};

struct Accuracy {
  // Leave-one-out: over `predicted_poses` used poses, the RMS of the 3D error (m) and of the
  // image error (px) of each pose's circle centre predicted by the transform solved without it.
  int predicted_poses = 0;
  double prediction_rms = 0;          // m
  double prediction_px_rms = 0;       // px; 0 with no camera model given
  std::vector<RangeAccuracy> ranges;  // at kAccuracyRanges; empty without a covariance
};

// A pose's leave-one-out prediction: the camera-frame circle centre the transform solved without
// it predicts, and the one the camera measured.
struct Prediction {
  Eigen::Vector3d predicted = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured = Eigen::Vector3d::Zero();
};

// The 1-sigma of `T_camera_lidar`, 6x6 as the result file holds it, restated at kAccuracyRanges
// for the camera `k` (its image size gives the field of view; without one, the principal point's
// surroundings at twice it). Rays the lens model cannot take are skipped.
std::vector<RangeAccuracy> RangeMisplacement(const Rigid3& T_camera_lidar,
                                             const Eigen::Matrix<double, 6, 6>& covariance,
                                             const Intrinsics& k);

// The leave-one-out predictions summed up; with `k` the image errors too.
Accuracy PredictionAccuracy(const std::vector<Prediction>& predictions, const Intrinsics* k);

}  // namespace ringcal::extrinsic
