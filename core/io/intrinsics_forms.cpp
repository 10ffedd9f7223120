#include "io/intrinsics_forms.h"

#include "common/input_limits.h"
#include "io/yaml_util.h"

namespace ringcal::intrinsics_forms {

namespace {

// A list of numbers; an error naming `key` otherwise.
bool Numbers(const YAML::Node& node, const std::string& key, std::vector<double>* out,
             std::string* error, StatusCode* code) {
  if (!node.IsDefined() || node.IsNull()) {
    *error = "key '" + key + "' is missing";
    *code = StatusCode::kNotFound;
    return false;
  }
  *code = StatusCode::kBadValue;  // every refusal from here on: a value of the wrong type
  if (!node.IsSequence()) {
    *error = "key '" + key + "' should be a list of numbers";
    return false;
  }
  for (const YAML::Node& v : node) {
    const auto d = yaml::Get<double>(v, key, "a list of numbers", error);
    if (!error->empty()) return false;
    if (!d) {
      *error = "key '" + key + "' should be a list of numbers";
      return false;
    }
    out->push_back(*d);
  }
  return true;
}

// A ROS {rows, cols, data} matrix.
bool RosMatrix(const YAML::Node& node, const std::string& key, std::vector<double>* values,
               int* rows, int* cols, std::string* err, StatusCode* code) {
  if (!node.IsDefined() || node.IsNull()) {
    *err = "key '" + key + "' is missing";
    *code = StatusCode::kNotFound;
    return false;
  }
  // A key absent from a mapping is a zombie node in yaml-cpp: asking its type throws.
  if (!node.IsMap() || !node["data"].IsDefined() || !node["data"].IsSequence()) {
    *err = "key '" + key + "' should be a mapping with rows, cols and a list 'data'";
    *code = StatusCode::kBadValue;
    return false;
  }
  *rows = yaml::Get<int>(node["rows"], key + ".rows", "a whole number", err).value_or(-1);
  *cols = yaml::Get<int>(node["cols"], key + ".cols", "a whole number", err).value_or(-1);
  if (!Numbers(node["data"], key + ".data", values, err, code)) return false;
  if (*rows < 0 || *cols < 0 || static_cast<size_t>(*rows) * *cols != values->size()) {
    *code = StatusCode::kBadValue;  // rows or cols of the wrong type
    if (err->empty()) {
      *err = "key '" + key + "': rows x cols does not match the " + std::to_string(values->size()) +
             " values of 'data'";
      *code = StatusCode::kInconsistent;
    }
    return false;
  }
  return true;
}

// fx, fy, cx, cy from a row-major 3x3 camera matrix.
bool FromCameraMatrix(const std::vector<double>& m, const std::string& key, Intrinsics* k,
                      std::string* error, StatusCode* code) {
  *code = StatusCode::kBadValue;  // every refusal here: the matrix is not a camera matrix
  if (m.size() != 9) {
    *error = "key '" + key + "' should hold 9 numbers (3x3), it holds " + std::to_string(m.size());
    return false;
  }
  if (m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 || m[8] != 1) {
    *error = "key '" + key + "' should be [fx 0 cx; 0 fy cy; 0 0 1] (ringcal models no skew)";
    return false;
  }
  k->fx = m[0];
  k->cx = m[2];
  k->fy = m[4];
  k->cy = m[5];
  return true;
}

// The lens from an optional distortion_model key and the coefficients read.
bool SetLens(const YAML::Node& model_node, const std::string& key, Intrinsics* k,
             std::string* error, StatusCode* code) {
  const auto model = yaml::Get<std::string>(model_node, key, "a string", error);
  if (!error->empty()) {
    *code = StatusCode::kBadValue;
    return false;
  }
  if (!model) return true;  // no model named: a pinhole, OpenCV's order
  const auto lens = LensOfDistortionModel(*model, k->distortion.size(), key, error, code);
  if (!lens) return false;
  k->lens = *lens;
  return true;
}

}  // namespace

std::optional<LensModel> LensOfDistortionModel(const std::string& name, size_t count,
                                               const std::string& key, std::string* error,
                                               StatusCode* code) {
  auto expect = [&](LensModel lens, std::initializer_list<size_t> counts,
                    const char* what) -> std::optional<LensModel> {
    for (size_t c : counts)
      if (c == count) return lens;
    *error = "key '" + key + "': distortion model '" + name + "' takes " + what + ", there are " +
             std::to_string(count);
    *code = StatusCode::kInconsistent;
    return std::nullopt;
  };
  if (name == "plumb_bob") return expect(LensModel::kPinhole, {0, 4, 5}, "4 or 5 coefficients");
  if (name == "rational_polynomial") return expect(LensModel::kPinhole, {0, 8}, "8 coefficients");
  if (name == "radtan") return expect(LensModel::kPinhole, {0, 4}, "4 coefficients (k1 k2 p1 p2)");
  if (name == "none") return expect(LensModel::kPinhole, {0}, "no coefficients");
  if (name == "equidistant" || name == "fisheye")
    return expect(LensModel::kFisheye, {0, 4}, "4 coefficients (k1..k4)");
  *error = "key '" + key + "': distortion model '" + name +
           "' is not supported (plumb_bob, rational_polynomial, radtan, equidistant, fisheye, "
           "none)";
  *code = StatusCode::kUnsupported;
  return std::nullopt;
}

std::string DistortionModelName(const Intrinsics& k) {
  if (k.lens == LensModel::kFisheye) return "fisheye";
  if (k.distortion.size() <= 5) return "plumb_bob";
  if (k.distortion.size() == 8) return "rational_polynomial";
  return "";
}

std::optional<Intrinsics> FromRosCalibration(const YAML::Node& doc, std::string* error,
                                             StatusCode* code) {
  Intrinsics k;
  std::vector<double> m;
  int rows = 0, cols = 0;
  if (!RosMatrix(doc["camera_matrix"], "camera_matrix", &m, &rows, &cols, error, code)) return {};
  if (rows != 3 || cols != 3) {
    *error = "key 'camera_matrix' should be 3x3";
    *code = StatusCode::kBadValue;
    return {};
  }
  if (!FromCameraMatrix(m, "camera_matrix", &k, error, code)) return {};
  if (doc["distortion_coefficients"].IsDefined()) {
    if (!RosMatrix(doc["distortion_coefficients"], "distortion_coefficients", &k.distortion, &rows,
                   &cols, error, code))
      return {};
    if (rows != 1 && cols != 1) {
      *error = "key 'distortion_coefficients' should be 1xN or Nx1";
      *code = StatusCode::kBadValue;
      return {};
    }
  }
  if (!SetLens(doc["distortion_model"], "distortion_model", &k, error, code)) return {};
  k.image_width =
      yaml::Get<int>(doc["image_width"], "image_width", "a whole number", error).value_or(0);
  k.image_height =
      yaml::Get<int>(doc["image_height"], "image_height", "a whole number", error).value_or(0);
  if (!error->empty()) {
    *code = StatusCode::kBadValue;
    return {};
  }
  return k;
}

std::optional<Intrinsics> FromCameraInfoMessage(const YAML::Node& doc, std::string* error,
                                                StatusCode* code) {
  // ROS 1 prints the matrices in capitals, ROS 2 in small letters.
  const bool ros2 = !doc["K"].IsDefined();
  const std::string k_key = ros2 ? "k" : "K", d_key = ros2 ? "d" : "D";
  Intrinsics k;
  std::vector<double> m;
  if (!Numbers(doc[k_key], k_key, &m, error, code) || !FromCameraMatrix(m, k_key, &k, error, code))
    return {};
  if (doc[d_key].IsDefined() && !Numbers(doc[d_key], d_key, &k.distortion, error, code)) return {};
  if (!SetLens(doc["distortion_model"], "distortion_model", &k, error, code)) return {};
  k.image_width = yaml::Get<int>(doc["width"], "width", "a whole number", error).value_or(0);
  k.image_height = yaml::Get<int>(doc["height"], "height", "a whole number", error).value_or(0);
  if (!error->empty()) {
    *code = StatusCode::kBadValue;
    return {};
  }
  return k;
}

std::optional<Intrinsics> FromKalibrCamchain(const YAML::Node& doc, std::string* error,
                                             StatusCode* code) {
  // cam0, or the one camera of a chain with another name. (A node of yaml-cpp assigned to
  // another shares it, and an absent key's node cannot be assigned to: copies only, here.)
  std::string name = "cam0";
  std::optional<YAML::Node> cam;
  if (doc[name].IsDefined()) cam.emplace(doc[name]);
  for (const auto& entry : doc) {
    if (name == "cam0" && cam) break;  // cam0 named: the others are not looked at
    if (!entry.second.IsMap() || !entry.second["intrinsics"].IsDefined()) continue;
    if (cam) {
      *error = "a Kalibr camchain of several cameras without cam0: which one is not clear";
      *code = StatusCode::kNotFound;
      return {};
    }
    name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    cam.emplace(entry.second);
  }
  if (!cam || !cam->IsMap()) {
    *error = "key 'cam0' should be a camera's mapping";
    *code = StatusCode::kBadValue;
    return {};
  }
  const std::string at = name + ".";
  const auto camera_model =
      yaml::Get<std::string>((*cam)["camera_model"], at + "camera_model", "a string", error);
  if (!error->empty()) {
    *code = StatusCode::kBadValue;
    return {};
  }
  if (camera_model && *camera_model != "pinhole") {
    *error = "key '" + at + "camera_model': '" + *camera_model +
             "' is not supported (pinhole, with distortion_model radtan, equidistant or none)";
    *code = StatusCode::kUnsupported;
    return {};
  }
  std::vector<double> in;
  if (!Numbers((*cam)["intrinsics"], at + "intrinsics", &in, error, code)) return {};
  if (in.size() != 4) {
    *error = "key '" + at + "intrinsics' should be [fu, fv, pu, pv]";
    *code = StatusCode::kBadValue;
    return {};
  }
  Intrinsics k;
  k.fx = in[0];
  k.fy = in[1];
  k.cx = in[2];
  k.cy = in[3];
  if ((*cam)["distortion_coeffs"].IsDefined() &&
      !Numbers((*cam)["distortion_coeffs"], at + "distortion_coeffs", &k.distortion, error, code))
    return {};
  if (!SetLens((*cam)["distortion_model"], at + "distortion_model", &k, error, code)) return {};
  if ((*cam)["resolution"].IsDefined()) {
    std::vector<double> size;
    if (!Numbers((*cam)["resolution"], at + "resolution", &size, error, code)) return {};
    auto whole = [](double v) {
      return v >= 0 && v <= kMaxImageSidePx && v == static_cast<int>(v);
    };
    if (size.size() != 2 || !whole(size[0]) || !whole(size[1])) {
      *error = "key '" + at + "resolution' should be [width, height] in whole pixels, at most " +
               std::to_string(kMaxImageSidePx);
      *code = StatusCode::kBadValue;
      return {};
    }
    k.image_width = static_cast<int>(size[0]);
    k.image_height = static_cast<int>(size[1]);
  }
  return k;
}

}  // namespace ringcal::intrinsics_forms
