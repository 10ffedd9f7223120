// The OpenCV FileStorage and Autoware CameraExtrinsicMat exports (both OpenCV YAML).
#include <Eigen/Core>  // before OpenCV's Eigen bridge, which needs it
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "io/exports.h"
#include "io/intrinsics_forms.h"
#include "io/opencv_matrix.h"

namespace ringcal::exports {

namespace {

cv::Mat ToCv(const Eigen::Matrix4d& m) {
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

// The camera matrix, the distortion and (unless model_key is null) the lens's distortion model,
// under the format's keys.
void WriteCamera(cv::FileStorage& fs, const CalibrationResult& r, const char* k_key,
                 const char* d_key, const char* model_key) {
  if (!r.intrinsics) {
    fs.writeComment("No camera intrinsics in this result.");
    return;
  }
  const Intrinsics& k = *r.intrinsics;
  const cv::Mat km = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  fs << k_key << km;
  std::vector<double> d = k.distortion;
  if (d.empty()) d.assign(k.lens == LensModel::kFisheye ? 4 : 5, 0.0);
  fs << d_key << cv::Mat(1, static_cast<int>(d.size()), CV_64F, d.data()).clone();
  const std::string model = intrinsics_forms::DistortionModelName(k);
  if (model_key && !model.empty()) fs << model_key << model;
}

// A rigid transform's homogeneous matrix: 4 x 4 values.
constexpr int kHomogeneousValues = 16;

StatusOr<Rigid3> ReadMatrix4(const std::string& text, const char* key) {
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened())
      return Status::Error(StatusCode::kMalformed, "OpenCV cannot parse the text");
    const cv::FileNode node = fs[key];
    if (Status bad = CheckOpenCvMatrix(node, key, kHomogeneousValues); !bad.ok()) return bad;
    cv::Mat m;
    node >> m;
    if (m.rows != 4 || m.cols != 4)
      return Status::Error(StatusCode::kBadValue,
                           std::string("'") + key + "' should be a 4x4 matrix");
    m.convertTo(m, CV_64F);
    Eigen::Matrix4d e;
    cv::cv2eigen(m, e);
    return Rigid3::FromMatrix(e);
  } catch (const cv::Exception& e) {
    return Status::Error(StatusCode::kMalformed, "OpenCV cannot parse the text: " + e.msg);
  } catch (const std::exception& e) {  // its parser can give up with a std::length_error
    return Status::Error(StatusCode::kMalformed,
                         std::string("OpenCV cannot parse the text: ") + e.what());
  }
}

}  // namespace

std::string OpenCvText(const CalibrationResult& r) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs.writeComment(
      "ringcal calibration. T_camera_lidar maps lidar points into the camera optical frame "
      "(x right, y down, z forward): p_camera = R * p_lidar + t, metres.");
  fs << "T_camera_lidar" << ToCv(r.T_camera_lidar.Matrix());
  WriteCamera(fs, r, "camera_matrix", "distortion_coefficients", "distortion_model");
  if (r.intrinsics && r.intrinsics->image_width > 0) {
    fs << "image_width" << r.intrinsics->image_width;
    fs << "image_height" << r.intrinsics->image_height;
  }
  return fs.releaseAndGetString();
}

std::string AutowareText(const CalibrationResult& r) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs.writeComment(
      "ringcal calibration for Autoware. CameraExtrinsicMat is T_lidar_camera: the camera pose "
      "in the lidar frame, p_lidar = R * p_camera + t (the inverse of T_camera_lidar).");
  fs << "CameraExtrinsicMat" << ToCv(r.T_camera_lidar.Inverse().Matrix());
  WriteCamera(fs, r, "CameraMat", "DistCoeff", nullptr);
  const int w = r.intrinsics ? r.intrinsics->image_width : 0;
  const int h = r.intrinsics ? r.intrinsics->image_height : 0;
  fs << "ImageSize" << std::vector<int>{w, h};
  fs << "ReprojectionError" << 0;
  // Autoware's own key, last as its calibration tool writes it; plumb_bob where no model is named.
  const std::string model =
      r.intrinsics ? intrinsics_forms::DistortionModelName(*r.intrinsics) : std::string();
  fs << "DistModel" << (model.empty() ? std::string("plumb_bob") : model);
  return fs.releaseAndGetString();
}

StatusOr<Rigid3> ParseOpenCv(const std::string& text) {
  return ReadMatrix4(text, "T_camera_lidar");
}

StatusOr<Rigid3> ParseAutoware(const std::string& text) {
  auto T_lidar_camera = ReadMatrix4(text, "CameraExtrinsicMat");
  if (!T_lidar_camera) return T_lidar_camera.status();
  return T_lidar_camera->Inverse();
}

}  // namespace ringcal::exports
