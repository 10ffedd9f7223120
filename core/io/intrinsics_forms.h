// The intrinsics file forms read by ReadIntrinsics (io/intrinsics_io.h), each to its lens model:
// the YAML ones here, OpenCV FileStorage in intrinsics_io.cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "camera/intrinsics.h"
#include "common/status.h"

namespace ringcal::intrinsics_forms {

// The lens of a `distortion_model` name (ROS: plumb_bob, rational_polynomial, equidistant,
// fisheye; Kalibr: radtan, equidistant, none) with `count` coefficients; an error naming `key`
// when the name is unknown (kUnsupported) or the count is not the model's (kInconsistent).
std::optional<LensModel> LensOfDistortionModel(const std::string& name, size_t count,
                                               const std::string& key, std::string* error,
                                               StatusCode* code);

// The distortion_model name ringcal writes for a lens: fisheye, plumb_bob (up to 5 coefficients)
// or rational_polynomial (8); empty for OpenCV's 12- and 14-coefficient forms, which have none.
std::string DistortionModelName(const Intrinsics& k);

// Each reads its form from a parsed YAML mapping, or says why not (the key and the reason, and
// the reason's kind in *code).
// ROS camera_calibration_parsers: camera_matrix / distortion_coefficients {rows, cols, data}.
std::optional<Intrinsics> FromRosCalibration(const YAML::Node& doc, std::string* error,
                                             StatusCode* code);
// A CameraInfo message as `rostopic echo` (K, D) or `ros2 topic echo` (k, d) prints it.
std::optional<Intrinsics> FromCameraInfoMessage(const YAML::Node& doc, std::string* error,
                                                StatusCode* code);
// Kalibr's camchain: camera cam0 (or the only one), camera_model pinhole.
std::optional<Intrinsics> FromKalibrCamchain(const YAML::Node& doc, std::string* error,
                                             StatusCode* code);

}  // namespace ringcal::intrinsics_forms
