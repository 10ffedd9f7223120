#include "io/intrinsics_io.h"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <opencv2/core.hpp>

#include "common/files.h"
#include "io/yaml_util.h"

namespace ringcal {

namespace fs = std::filesystem;

namespace {

StatusOr<Intrinsics> Finish(Intrinsics k, const fs::path& path) {
  std::string why;
  if (!k.Check(&why)) return Status::Error(FileError(path, why));
  return k;
}

StatusOr<Intrinsics> ReadOpenCv(const std::string& text, const fs::path& path) {
  auto error = [&](const std::string& reason) { return Status::Error(FileError(path, reason)); };
  Intrinsics k;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) return error("OpenCV cannot parse the file");
    const cv::FileNode km = fs["camera_matrix"];
    if (km.empty()) return error("key 'camera_matrix' is missing");
    cv::Mat m;
    km >> m;
    if (m.rows != 3 || m.cols != 3)
      return error("'camera_matrix' should be a 3x3 matrix, it is " + std::to_string(m.rows) + "x" +
                   std::to_string(m.cols));
    m.convertTo(m, CV_64F);
    if (m.at<double>(0, 1) != 0.0 || m.at<double>(1, 0) != 0.0 || m.at<double>(2, 0) != 0.0 ||
        m.at<double>(2, 1) != 0.0 || m.at<double>(2, 2) != 1.0)
      return error("'camera_matrix' should be [fx 0 cx; 0 fy cy; 0 0 1] (ringcal models no skew)");
    k.fx = m.at<double>(0, 0);
    k.fy = m.at<double>(1, 1);
    k.cx = m.at<double>(0, 2);
    k.cy = m.at<double>(1, 2);
    const cv::FileNode dn = fs["distortion_coefficients"];
    if (!dn.empty()) {
      cv::Mat d;
      dn >> d;
      if (!d.empty()) {
        if (d.rows != 1 && d.cols != 1)
          return error("'distortion_coefficients' should be 1xN or Nx1");
        d.convertTo(d, CV_64F);
        k.distortion.assign(d.begin<double>(), d.end<double>());
      }
    }
    const cv::FileNode w = fs["image_width"], h = fs["image_height"];
    if (!w.empty()) {
      if (!w.isInt()) return error("key 'image_width' should be a whole number");
      k.image_width = static_cast<int>(w);
    }
    if (!h.empty()) {
      if (!h.isInt()) return error("key 'image_height' should be a whole number");
      k.image_height = static_cast<int>(h);
    }
  } catch (const cv::Exception& e) {
    return error("OpenCV cannot parse the file: " + e.msg);
  } catch (const std::exception& e) {  // its parser can give up with a std::length_error
    return error(std::string("OpenCV cannot parse the file: ") + e.what());
  }
  return Finish(k, path);
}

// A ROS {rows, cols, data} matrix.
bool RosMatrix(const YAML::Node& node, const std::string& key, std::vector<double>* values,
               int* rows, int* cols, std::string* err) {
  if (!node.IsDefined() || node.IsNull()) {
    *err = "key '" + key + "' is missing";
    return false;
  }
  // A key absent from a mapping is a zombie node in yaml-cpp: asking its type throws.
  if (!node.IsMap() || !node["data"].IsDefined() || !node["data"].IsSequence()) {
    *err = "key '" + key + "' should be a mapping with rows, cols and a list 'data'";
    return false;
  }
  *rows = yaml::Get<int>(node["rows"], key + ".rows", "a whole number", err).value_or(-1);
  *cols = yaml::Get<int>(node["cols"], key + ".cols", "a whole number", err).value_or(-1);
  for (const auto& v : node["data"]) {
    auto d = yaml::Get<double>(v, key + ".data", "a list of numbers", err);
    if (!err->empty()) return false;
    values->push_back(d.value_or(0.0));
  }
  if (*rows < 0 || *cols < 0 || static_cast<size_t>(*rows) * *cols != values->size()) {
    if (err->empty())
      *err = "key '" + key + "': rows x cols does not match the " + std::to_string(values->size()) +
             " values of 'data'";
    return false;
  }
  return true;
}

StatusOr<Intrinsics> ReadRos(const std::string& text, const fs::path& path) {
  auto error = [&](const std::string& reason) { return Status::Error(FileError(path, reason)); };
  std::string err;
  const YAML::Node doc = yaml::Parse(text, &err);
  if (!err.empty()) return error(err);
  if (!doc.IsMap()) return error("not a camera_info YAML mapping");
  Intrinsics k;
  std::vector<double> m;
  int rows = 0, cols = 0;
  if (!RosMatrix(doc["camera_matrix"], "camera_matrix", &m, &rows, &cols, &err)) return error(err);
  if (rows != 3 || cols != 3) return error("'camera_matrix' should be 3x3");
  if (m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 || m[8] != 1)
    return error("'camera_matrix' should be [fx 0 cx; 0 fy cy; 0 0 1] (ringcal models no skew)");
  k.fx = m[0];
  k.cx = m[2];
  k.fy = m[4];
  k.cy = m[5];
  const auto model =
      yaml::Get<std::string>(doc["distortion_model"], "distortion_model", "a string", &err);
  if (!err.empty()) return error(err);
  if (model && *model != "plumb_bob" && *model != "rational_polynomial")
    return error("distortion_model '" + *model +
                 "' is not supported (plumb_bob or rational_polynomial)");
  if (doc["distortion_coefficients"].IsDefined()) {
    std::vector<double> d;
    if (!RosMatrix(doc["distortion_coefficients"], "distortion_coefficients", &d, &rows, &cols,
                   &err))
      return error(err);
    if (rows != 1 && cols != 1) return error("'distortion_coefficients' should be 1xN or Nx1");
    k.distortion = d;
  }
  k.image_width =
      yaml::Get<int>(doc["image_width"], "image_width", "a whole number", &err).value_or(0);
  k.image_height =
      yaml::Get<int>(doc["image_height"], "image_height", "a whole number", &err).value_or(0);
  if (!err.empty()) return error(err);
  return Finish(k, path);
}

}  // namespace

StatusOr<Intrinsics> ReadIntrinsics(const fs::path& path) {
  auto text = ReadFileBytes(path);
  if (!text) return text.status();
  if (text->empty()) return Status::Error(FileError(path, "the file is empty"));
  if (text->rfind("%YAML:1.0", 0) == 0 || text->rfind("%YAML 1.0", 0) == 0)
    return ReadOpenCv(*text, path);
  return ReadRos(*text, path);
}

std::string IntrinsicsToOpenCvYaml(const Intrinsics& k) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs.writeComment("Camera intrinsics written by ringcal (pinhole, OpenCV distortion order).");
  if (k.image_width > 0) fs << "image_width" << k.image_width;
  if (k.image_height > 0) fs << "image_height" << k.image_height;
  cv::Mat km = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  fs << "camera_matrix" << km;
  std::vector<double> d = k.distortion;
  if (d.empty()) d.assign(5, 0.0);
  fs << "distortion_coefficients" << cv::Mat(1, static_cast<int>(d.size()), CV_64F, d.data());
  return fs.releaseAndGetString();
}

Status WriteIntrinsicsOpenCv(const Intrinsics& k, const fs::path& path) {
  std::string why;
  if (!k.Check(&why)) return Status::Error(FileError(path, "not written: " + why));
  return WriteFileAtomically(path, IntrinsicsToOpenCvYaml(k));
}

}  // namespace ringcal
