// Exports of a calibration result for other stacks (docs/formats.md section 3). Each writer states
// the direction and frames in a comment where its format allows one; each has a reader that
// gives the transform back as T_camera_lidar, used by the round-trip tests and to compare a
// result with what another tool exported.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/status.h"
#include "io/result.h"

namespace ringcal {

enum class ExportFormat {
  kOpenCv,    // "opencv": OpenCV FileStorage YAML, T_camera_lidar + camera_matrix + distortion
  kKitti,     // "kitti": calib_velo_to_cam.txt, R and T from lidar (velodyne) to camera
  kRos,       // "ros": static_transform_publisher lines (ROS 2 and ROS 1) and launch snippets
  kUrdf,      // "urdf": a fixed <joint> from the camera link to the lidar link
  kAutoware,  // "autoware": CameraExtrinsicMat YAML, which holds T_lidar_camera
};
const std::vector<ExportFormat>& AllExportFormats();
std::string ToString(ExportFormat format);
std::optional<ExportFormat> ExportFormatFromString(const std::string& name);
// One sentence on what the file holds, with the frames and the direction spelled out.
std::string DescribeExport(ExportFormat format);
// A sensible file name for the format ("calib_velo_to_cam.txt" for KITTI).
std::string DefaultExportFileName(ExportFormat format);

struct ExportOptions {
  // The camera frame is the optical frame (x right, y down, z forward).
  std::string camera_frame = "camera_optical_frame";
  std::string lidar_frame = "lidar";
  // ROS and URDF: publish the camera as child of the lidar (T_lidar_camera) instead of the lidar
  // as child of the camera (T_camera_lidar).
  bool inverse = false;
  // False with the reason in *why, and its kind in *code when given (kBadValue for a name that is
  // not a frame name, kInconsistent for the same name twice).
  bool Check(std::string* why, StatusCode* code = nullptr) const;
};

StatusOr<std::string> ExportToText(ExportFormat format, const CalibrationResult& result,
                                   const ExportOptions& options = {});
Status WriteExport(ExportFormat format, const CalibrationResult& result,
                   const std::filesystem::path& path, const ExportOptions& options = {});

// Parses an exported text back into T_camera_lidar. For ROS and URDF the frame names in the text,
// matched against `options`, tell the direction.
StatusOr<Rigid3> TransformFromExport(ExportFormat format, const std::string& text,
                                     const ExportOptions& options = {});

// "FORMAT:FILE" as given to `--export`.
struct ExportRequest {
  ExportFormat format;
  std::filesystem::path path;
};
StatusOr<ExportRequest> ParseExportRequest(const std::string& spec);

// Writers and readers per format (export_*.cpp).
namespace exports {
std::string FormatDouble(double v);  // shortest text that reads back to the same double
std::string OpenCvText(const CalibrationResult& r);
std::string AutowareText(const CalibrationResult& r);
std::string KittiText(const CalibrationResult& r);
std::string RosText(const CalibrationResult& r, const ExportOptions& o);
std::string UrdfText(const CalibrationResult& r, const ExportOptions& o);
StatusOr<Rigid3> ParseOpenCv(const std::string& text);
StatusOr<Rigid3> ParseAutoware(const std::string& text);
StatusOr<Rigid3> ParseKitti(const std::string& text);
StatusOr<Rigid3> ParseRos(const std::string& text, const ExportOptions& o);
StatusOr<Rigid3> ParseUrdf(const std::string& text, const ExportOptions& o);
}  // namespace exports

}  // namespace ringcal
