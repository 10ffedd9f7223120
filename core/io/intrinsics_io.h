// Camera intrinsics files, each with its lens model (docs/formats.md has an example of each):
// read from OpenCV FileStorage YAML (what OpenCV's calibration sample writes), ROS
// camera_calibration_parsers YAML, a CameraInfo message as `rostopic echo` / `ros2 topic echo`
// prints it, and Kalibr's camchain YAML; written as OpenCV FileStorage YAML.
#pragma once

#include <filesystem>
#include <string>

#include "camera/intrinsics.h"
#include "common/status.h"

namespace ringcal {

// A file starting with "%YAML:1.0" is OpenCV's (read by cv::FileStorage); other YAML (read by
// yaml-cpp) by its keys: camera_matrix (ROS calibration), K or k (CameraInfo message), cam0 or a
// single camera (Kalibr).
StatusOr<Intrinsics> ReadIntrinsics(const std::filesystem::path& path);

// OpenCV FileStorage YAML text: camera_matrix, distortion_coefficients, distortion_model (the
// lens), image_width/height.
std::string IntrinsicsToOpenCvYaml(const Intrinsics& intrinsics);
Status WriteIntrinsicsOpenCv(const Intrinsics& intrinsics, const std::filesystem::path& path);

}  // namespace ringcal
