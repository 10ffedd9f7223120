// Camera intrinsics files: OpenCV FileStorage YAML (what OpenCV's calibration sample writes) and
// ROS camera_info YAML are read; OpenCV FileStorage YAML is written.
#pragma once

#include <filesystem>
#include <string>

#include "camera/intrinsics.h"
#include "common/status.h"

namespace ringcal {

// Reads either format: a file starting with "%YAML:1.0" is OpenCV's (read by cv::FileStorage),
// any other YAML is read as ROS camera_info (by yaml-cpp).
StatusOr<Intrinsics> ReadIntrinsics(const std::filesystem::path& path);

// OpenCV FileStorage YAML text: camera_matrix, distortion_coefficients, image_width/height.
std::string IntrinsicsToOpenCvYaml(const Intrinsics& intrinsics);
Status WriteIntrinsicsOpenCv(const Intrinsics& intrinsics, const std::filesystem::path& path);

}  // namespace ringcal
