// Pinhole camera intrinsics (paper eq. 5) with optional OpenCV lens distortion.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace ringcal {

// How the camera intrinsics of a calibration are obtained (`--camera-model`). The names are the
// strings used on the command line and in result files.
enum class CameraModel {
  kGiven,     // "given": read from a file and used as is
  kOneFocal,  // "one-focal": estimated from the target, fx = fy (unit aspect ratio)
  kTwoFocal,  // "two-focal": estimated from the target, fx and fy free
};
std::string ToString(CameraModel model);
std::optional<CameraModel> CameraModelFromString(const std::string& name);

struct Intrinsics {
  double fx = 0, fy = 0;  // focal lengths, pixels
  double cx = 0, cy = 0;  // principal point, pixels; (0,0) is the centre of the top-left pixel
  // OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1..s4[, tx, ty]]]]); empty = no distortion.
  std::vector<double> distortion;
  int image_width = 0, image_height = 0;  // 0 = unknown

  Eigen::Matrix3d K() const;
  bool HasDistortion() const;
  // Whether the values can be used: finite, positive focal lengths, an OpenCV distortion length.
  bool Check(std::string* why) const;
};

// Distortion vector lengths that OpenCV accepts.
bool IsValidDistortionLength(size_t n);

}  // namespace ringcal
