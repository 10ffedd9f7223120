#include "io/exports.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "common/files.h"
#include "common/text_limits.h"

namespace ringcal {

const std::vector<ExportFormat>& AllExportFormats() {
  static const std::vector<ExportFormat> all = {ExportFormat::kOpenCv, ExportFormat::kKitti,
                                                ExportFormat::kRos, ExportFormat::kUrdf,
                                                ExportFormat::kAutoware};
  return all;
}

std::string ToString(ExportFormat format) {
  switch (format) {
    case ExportFormat::kOpenCv:
      return "opencv";
    case ExportFormat::kKitti:
      return "kitti";
    case ExportFormat::kRos:
      return "ros";
    case ExportFormat::kUrdf:
      return "urdf";
    case ExportFormat::kAutoware:
      return "autoware";
  }
  return "opencv";
}

std::optional<ExportFormat> ExportFormatFromString(const std::string& name) {
  for (ExportFormat f : AllExportFormats())
    if (ToString(f) == name) return f;
  return std::nullopt;
}

std::string DescribeExport(ExportFormat format) {
  switch (format) {
    case ExportFormat::kOpenCv:
      return "OpenCV FileStorage YAML: T_camera_lidar (4x4, lidar -> camera, p_camera = R p_lidar "
             "+ t), camera_matrix, distortion_coefficients, image size";
    case ExportFormat::kKitti:
      return "KITTI calib_velo_to_cam.txt: R (row-major) and T from the lidar (velodyne) frame to "
             "the camera frame";
    case ExportFormat::kRos:
      return "ROS static_transform_publisher (ROS 2 and ROS 1) and launch snippets: the lidar "
             "frame as child of the camera optical frame (or the inverse)";
    case ExportFormat::kUrdf:
      return "URDF fixed <joint>: parent = camera optical frame, child = lidar, origin = pose of "
             "the lidar in the camera frame (or the inverse)";
    case ExportFormat::kAutoware:
      return "Autoware CameraExtrinsicMat YAML: T_lidar_camera, the camera pose in the lidar "
             "frame (the inverse of T_camera_lidar), with CameraMat and DistCoeff";
  }
  return "";
}

std::string DefaultExportFileName(ExportFormat format) {
  switch (format) {
    case ExportFormat::kOpenCv:
      return "T_camera_lidar_opencv.yaml";
    case ExportFormat::kKitti:
      return "calib_velo_to_cam.txt";
    case ExportFormat::kRos:
      return "static_transform_publisher.txt";
    case ExportFormat::kUrdf:
      return "camera_lidar_joint.urdf";
    case ExportFormat::kAutoware:
      return "autoware_camera_extrinsic.yaml";
  }
  return "export.txt";
}

bool ExportOptions::Check(std::string* why, StatusCode* code) const {
  // A ROS frame name: a letter or '_', then letters, digits, '_' or '/'; checked by hand (a
  // std::regex recurses once per character: a 50,000-character name overflowed the stack).
  constexpr size_t kMaxFrameName = 256;  // characters; ROS's own names are far shorter
  auto is_frame = [](const std::string& f) {
    if (f.empty() || f.size() > kMaxFrameName) return false;
    auto letter = [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)) || ch == '_'; };
    if (!letter(f[0])) return false;
    for (char ch : f)
      if (!letter(ch) && !std::isdigit(static_cast<unsigned char>(ch)) && ch != '/') return false;
    return true;
  };
  for (const std::string* f : {&camera_frame, &lidar_frame}) {
    if (!is_frame(*f)) {
      if (why)
        *why = "frame name '" + ShownText(*f) + "' must be letters, digits, '_' or '/' (up to " +
               std::to_string(kMaxFrameName) + " characters)";
      if (code) *code = StatusCode::kBadValue;
      return false;
    }
  }
  if (camera_frame == lidar_frame) {
    if (why) *why = "the camera and lidar frames must have different names";
    if (code) *code = StatusCode::kInconsistent;
    return false;
  }
  return true;
}

StatusOr<std::string> ExportToText(ExportFormat format, const CalibrationResult& result,
                                   const ExportOptions& options) {
  std::string why;
  StatusCode code = StatusCode::kBadValue;
  if (!options.Check(&why, &code)) return Status::Error(code, why);
  if (!result.T_camera_lidar.IsFinite())
    return Status::Error(StatusCode::kBadValue, "the transform is not finite");
  switch (format) {
    case ExportFormat::kOpenCv:
      return exports::OpenCvText(result);
    case ExportFormat::kKitti:
      return exports::KittiText(result);
    case ExportFormat::kRos:
      return exports::RosText(result, options);
    case ExportFormat::kUrdf:
      return exports::UrdfText(result, options);
    case ExportFormat::kAutoware:
      return exports::AutowareText(result);
  }
  return Status::Error(StatusCode::kInternal, "unknown export format");
}

Status WriteExport(ExportFormat format, const CalibrationResult& result,
                   const std::filesystem::path& path, const ExportOptions& options) {
  auto text = ExportToText(format, result, options);
  if (!text) return Status::Error(text.code(), FileError(path, "not written: " + text.message()));
  return WriteFileAtomically(path, *text);
}

StatusOr<Rigid3> TransformFromExport(ExportFormat format, const std::string& text,
                                     const ExportOptions& options) {
  switch (format) {
    case ExportFormat::kOpenCv:
      return exports::ParseOpenCv(text);
    case ExportFormat::kKitti:
      return exports::ParseKitti(text);
    case ExportFormat::kRos:
      return exports::ParseRos(text, options);
    case ExportFormat::kUrdf:
      return exports::ParseUrdf(text, options);
    case ExportFormat::kAutoware:
      return exports::ParseAutoware(text);
  }
  return Status::Error(StatusCode::kInternal, "unknown export format");
}

StatusOr<ExportRequest> ParseExportRequest(const std::string& spec) {
  const size_t colon = spec.find(':');
  std::string names;
  for (ExportFormat f : AllExportFormats()) names += (names.empty() ? "" : ", ") + ToString(f);
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    return Status::Error(StatusCode::kBadValue,
                         "--export '" + spec + "' should be FORMAT:FILE, FORMAT one of " + names);
  const auto format = ExportFormatFromString(spec.substr(0, colon));
  if (!format)
    return Status::Error(StatusCode::kBadValue, "--export '" + spec + "': unknown format '" +
                                                    spec.substr(0, colon) + "' (one of " + names +
                                                    ")");
  return ExportRequest{*format, spec.substr(colon + 1)};
}

namespace exports {
std::string FormatDouble(double v) {
  if (v == 0.0) return "0";  // also folds -0
  char buf[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
}  // namespace exports

}  // namespace ringcal
