#include "io/intrinsics_io.h"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <opencv2/core.hpp>
#include <optional>

#include "common/files.h"
#include "io/intrinsics_forms.h"
#include "io/opencv_matrix.h"
#include "io/yaml_util.h"

namespace ringcal {

namespace fs = std::filesystem;

namespace {

StatusOr<Intrinsics> Finish(Intrinsics k, const fs::path& path) {
  std::string why;
  if (!k.Check(&why)) return Status::Error(StatusCode::kBadValue, FileError(path, why));
  return k;
}

// The most values an intrinsics matrix holds: a 3x3 camera matrix, or a distortion vector (14
// coefficients at most in OpenCV's rational + thin-prism + tilted model).
constexpr int kMaxMatrixValues = 14;

StatusOr<Intrinsics> ReadOpenCv(const std::string& text, const fs::path& path) {
  auto error = [&](StatusCode code, const std::string& reason) {
    return Status::Error(code, FileError(path, reason));
  };
  Intrinsics k;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) return error(StatusCode::kMalformed, "OpenCV cannot parse the file");
    const cv::FileNode km = fs["camera_matrix"];
    if (km.empty()) return error(StatusCode::kNotFound, "key 'camera_matrix' is missing");
    if (const Status bad = CheckOpenCvMatrix(km, "camera_matrix", kMaxMatrixValues); !bad.ok())
      return error(bad.code(), bad.message());
    cv::Mat m;
    km >> m;
    if (m.rows != 3 || m.cols != 3)
      return error(StatusCode::kBadValue, "'camera_matrix' should be a 3x3 matrix, it is " +
                                              std::to_string(m.rows) + "x" +
                                              std::to_string(m.cols));
    m.convertTo(m, CV_64F);
    if (m.at<double>(0, 1) != 0.0 || m.at<double>(1, 0) != 0.0 || m.at<double>(2, 0) != 0.0 ||
        m.at<double>(2, 1) != 0.0 || m.at<double>(2, 2) != 1.0)
      return error(StatusCode::kBadValue,
                   "'camera_matrix' should be [fx 0 cx; 0 fy cy; 0 0 1] (ringcal models no skew)");
    k.fx = m.at<double>(0, 0);
    k.fy = m.at<double>(1, 1);
    k.cx = m.at<double>(0, 2);
    k.cy = m.at<double>(1, 2);
    const cv::FileNode dn = fs["distortion_coefficients"];
    if (!dn.empty()) {
      if (const Status bad = CheckOpenCvMatrix(dn, "distortion_coefficients", kMaxMatrixValues);
          !bad.ok())
        return error(bad.code(), bad.message());
      cv::Mat d;
      dn >> d;
      if (!d.empty()) {
        if (d.rows != 1 && d.cols != 1)
          return error(StatusCode::kBadValue, "'distortion_coefficients' should be 1xN or Nx1");
        d.convertTo(d, CV_64F);
        k.distortion.assign(d.begin<double>(), d.end<double>());
      }
    }
    // The lens: a distortion_model name (as ROS writes it), or OpenCV's calibration sample's
    // fisheye_model flag (or a plain fisheye one).
    const cv::FileNode model = fs["distortion_model"];
    if (!model.empty()) {
      if (!model.isString())
        return error(StatusCode::kBadValue, "key 'distortion_model' should be a string");
      std::string why;
      StatusCode code = StatusCode::kUnsupported;
      const auto lens = intrinsics_forms::LensOfDistortionModel(
          static_cast<std::string>(model), k.distortion.size(), "distortion_model", &why, &code);
      if (!lens) return error(code, why);
      k.lens = *lens;
    }
    for (const char* flag : {"fisheye_model", "fisheye"}) {
      const cv::FileNode f = fs[flag];
      if (f.empty()) continue;
      if (!f.isInt())
        return error(StatusCode::kBadValue, std::string("key '") + flag + "' should be 0 or 1");
      if (static_cast<int>(f) != 0) {
        if (!model.empty() && k.lens != LensModel::kFisheye)
          return error(StatusCode::kInconsistent,
                       std::string("key '") + flag + "' says fisheye, 'distortion_model' does not");
        k.lens = LensModel::kFisheye;
      }
    }
    const cv::FileNode w = fs["image_width"], h = fs["image_height"];
    if (!w.empty()) {
      if (!w.isInt())
        return error(StatusCode::kBadValue, "key 'image_width' should be a whole number");
      k.image_width = static_cast<int>(w);
    }
    if (!h.empty()) {
      if (!h.isInt())
        return error(StatusCode::kBadValue, "key 'image_height' should be a whole number");
      k.image_height = static_cast<int>(h);
    }
  } catch (const cv::Exception& e) {
    return error(StatusCode::kMalformed, "OpenCV cannot parse the file: " + e.msg);
  } catch (const std::exception& e) {  // its parser can give up with a std::length_error
    return error(StatusCode::kMalformed, std::string("OpenCV cannot parse the file: ") + e.what());
  }
  return Finish(k, path);
}

// A Kalibr camchain: cam0, or a camera (a mapping with intrinsics) under another name.
bool IsKalibrCamchain(const YAML::Node& doc) {
  if (doc["cam0"].IsDefined()) return true;
  for (const auto& entry : doc)
    if (entry.second.IsMap() && entry.second["intrinsics"].IsDefined()) return true;
  return false;
}

}  // namespace

StatusOr<Intrinsics> ReadIntrinsics(const fs::path& path) {
  auto text = ReadFileBytes(path);
  if (!text) return text.status();
  if (text->empty())
    return Status::Error(StatusCode::kMalformed, FileError(path, "the file is empty"));
  if (text->rfind("%YAML:1.0", 0) == 0 || text->rfind("%YAML 1.0", 0) == 0)
    return ReadOpenCv(*text, path);
  auto error = [&](StatusCode code, const std::string& reason) {
    return Status::Error(code, FileError(path, reason));
  };
  std::string err;
  StatusCode code = StatusCode::kMalformed;
  const YAML::Node doc = yaml::Parse(*text, &err, &code);
  if (!err.empty()) return error(code, err);
  if (!doc.IsMap()) return error(StatusCode::kMalformed, "not an intrinsics YAML mapping");
  std::optional<Intrinsics> k;
  // ROS calibration files by their camera_matrix, or by their other keys when it is missing.
  bool ros_calibration = false;
  for (const char* key : {"camera_matrix", "distortion_coefficients", "rectification_matrix",
                          "projection_matrix", "camera_name", "image_width"})
    ros_calibration = ros_calibration || doc[key].IsDefined();
  if (ros_calibration)
    k = intrinsics_forms::FromRosCalibration(doc, &err, &code);
  else if (doc["K"].IsDefined() || doc["k"].IsDefined())
    k = intrinsics_forms::FromCameraInfoMessage(doc, &err, &code);
  else if (IsKalibrCamchain(doc))
    k = intrinsics_forms::FromKalibrCamchain(doc, &err, &code);
  else
    return error(
        StatusCode::kMalformed,
        "not an intrinsics file ringcal knows: no camera_matrix (OpenCV, ROS calibration), K or k "
        "(a CameraInfo message) or cam0 (Kalibr camchain) key");
  if (!k) return error(code, err);
  return Finish(*k, path);
}

std::string IntrinsicsToOpenCvYaml(const Intrinsics& k) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs.writeComment(k.lens == LensModel::kFisheye
                      ? "Camera intrinsics written by ringcal (fisheye: cv::fisheye's k1..k4)."
                      : "Camera intrinsics written by ringcal (pinhole, OpenCV distortion order).");
  if (k.image_width > 0) fs << "image_width" << k.image_width;
  if (k.image_height > 0) fs << "image_height" << k.image_height;
  cv::Mat km = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  fs << "camera_matrix" << km;
  std::vector<double> d = k.distortion;
  if (d.empty()) d.assign(k.lens == LensModel::kFisheye ? 4 : 5, 0.0);
  fs << "distortion_coefficients" << cv::Mat(1, static_cast<int>(d.size()), CV_64F, d.data());
  const std::string model = intrinsics_forms::DistortionModelName(k);
  if (!model.empty()) fs << "distortion_model" << model;
  return fs.releaseAndGetString();
}

Status WriteIntrinsicsOpenCv(const Intrinsics& k, const fs::path& path) {
  std::string why;
  if (!k.Check(&why))
    return Status::Error(StatusCode::kBadValue, FileError(path, "not written: " + why));
  return WriteFileAtomically(path, IntrinsicsToOpenCvYaml(k));
}

}  // namespace ringcal
