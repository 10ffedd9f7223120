// Camera intrinsics: the pinhole of paper eq. 5 with OpenCV's radial-tangential distortion, or a
// fisheye lens (OpenCV's cv::fisheye: equidistant, Kannala-Brandt k1..k4).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace ringcal {

// Where the camera intrinsics of a calibration come from (`--camera-model`). The names are the
// strings used on the command line and in result files.
enum class IntrinsicsSource {
  kGiven,     // "given": read from a file and used as is
  kOneFocal,  // "one-focal": estimated from the target, fx = fy (unit aspect ratio)
  kTwoFocal,  // "two-focal": estimated from the target, fx and fy free
  // "joint": two-focal, then refined together with the transform on the lidar's circles, which
  // say in metres how far away each ring is (extrinsic/joint_refine.h)
  kJoint,
  // "corners": a chessboard target's camera file refitted on the poses' own corners, when they
  // show it is not the camera's (camera/corner_calibration.h); never asked for, only reported
  kCorners,
};
std::string ToString(IntrinsicsSource model);
std::optional<IntrinsicsSource> IntrinsicsSourceFromString(const std::string& name);

// The lens's projection. The names are those of result files and `--lens`.
enum class LensModel {
  kPinhole,  // "pinhole": x/z, y/z through OpenCV's radial-tangential (and rational) distortion
  // "fisheye": the angle theta off the axis, theta_d = theta (1 + k1 theta^2 + k2 theta^4 +
  // k3 theta^6 + k4 theta^8), at radius theta_d from the principal point in focal units
  kFisheye,
};
std::string ToString(LensModel lens);
std::optional<LensModel> LensModelFromString(const std::string& name);

struct Intrinsics {
  LensModel lens = LensModel::kPinhole;
  double fx = 0, fy = 0;  // focal lengths, pixels
  double cx = 0, cy = 0;  // principal point, pixels; (0,0) is the centre of the top-left pixel
  // pinhole: OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1..s4[, tx, ty]]]]);
  // fisheye: k1, k2, k3, k4. Empty: none (a fisheye is then equidistant, theta_d = theta).
  std::vector<double> distortion;
  int image_width = 0, image_height = 0;  // 0 = unknown

  Eigen::Matrix3d K() const;
  // Whether pixels are not the pinhole's K (x/z, y/z): a fisheye, or nonzero distortion.
  bool HasDistortion() const;
  // Whether the values can be used: finite, positive focal lengths, a distortion length the lens
  // model takes.
  bool Check(std::string* why) const;
};

// Distortion vector lengths the lens model takes (OpenCV's for the pinhole; 0 or 4 for a fisheye).
bool IsValidDistortionLength(LensModel lens, size_t n);

}  // namespace ringcal
