#include "io/result_json.h"

#include <cmath>

#include "common/reason.h"
#include "common/text_limits.h"
#include "common/version.h"
#include "geometry/rotation.h"

namespace ringcal {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

template <typename M>
ordered_json MatrixRows(const M& m) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < m.rows(); ++r) {
    ordered_json row = ordered_json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

// Reads a rows x cols matrix of finite numbers from a list of lists.
template <int R, int C>
bool ReadMatrix(const json& node, const std::string& key, Eigen::Matrix<double, R, C>* m,
                std::string* error) {
  if (!node.is_array() || node.size() != R) {
    *error = "'" + key + "' should be a " + std::to_string(R) + "x" + std::to_string(C) +
             " matrix (a list of " + std::to_string(R) + " rows)";
    return false;
  }
  for (int r = 0; r < R; ++r) {
    if (!node[r].is_array() || node[r].size() != C) {
      *error = "'" + key + "' row " + std::to_string(r) + " should hold " + std::to_string(C) +
               " numbers";
      return false;
    }
    for (int c = 0; c < C; ++c) {
      if (!node[r][c].is_number() || !std::isfinite(node[r][c].get<double>())) {
        *error = "'" + key + "' holds a value that is not a finite number";
        return false;
      }
      (*m)(r, c) = node[r][c].get<double>();
    }
  }
  return true;
}

bool ReadNumber(const json& obj, const char* key, double* out, std::string* error) {
  if (!obj.contains(key)) return true;
  if (!obj[key].is_number() || !std::isfinite(obj[key].get<double>())) {
    *error = std::string("'") + key + "' should be a finite number";
    return false;
  }
  *out = obj[key].get<double>();
  return true;
}

// The accuracy block: the leave-one-out prediction and the 1-sigma at ranges.
ordered_json AccuracyToTree(const extrinsic::Accuracy& a) {
  ordered_json j;
  j["loo_poses"] = a.predicted_poses;
  j["loo_prediction_rms"] = a.prediction_rms;
  j["loo_prediction_px_rms"] = a.prediction_px_rms;
  ordered_json ranges = ordered_json::array();
  for (const extrinsic::RangeAccuracy& r : a.ranges)
    ranges.push_back({{"range", r.range}, {"image_px", r.image_px}, {"ray", r.ray_m}});
  j["at_range"] = ranges;
  return j;
}

// Damage in a file, not accuracy: a misplacement beyond this (m or px) is no result's.
constexpr double kMaxAccuracyValue = 1e6;

bool AccuracyFromTree(const json& j, extrinsic::Accuracy* a, std::string* error, StatusCode* code) {
  *code = StatusCode::kBadValue;  // every refusal but a list of too many ranges
  if (!j.is_object()) {
    *error = "'accuracy' should be a mapping";
    return false;
  }
  auto number = [&](const json& o, const char* key, double* out) {
    if (!ReadNumber(o, key, out, error)) return false;
    if (*out < 0 || *out > kMaxAccuracyValue) {
      *error = std::string("'accuracy.") + key + "' should be between 0 and " +
               std::to_string(static_cast<long>(kMaxAccuracyValue));
      return false;
    }
    return true;
  };
  double poses = 0;
  if (!number(j, "loo_poses", &poses) || !number(j, "loo_prediction_rms", &a->prediction_rms) ||
      !number(j, "loo_prediction_px_rms", &a->prediction_px_rms))
    return false;
  a->predicted_poses = static_cast<int>(poses);
  if (!j.contains("at_range")) return true;
  if (!j["at_range"].is_array() || j["at_range"].size() > extrinsic::kAccuracyRanges.size()) {
    *error = "'accuracy.at_range' should be a list of at most " +
             std::to_string(extrinsic::kAccuracyRanges.size()) + " ranges";
    if (j["at_range"].is_array()) *code = StatusCode::kTooLarge;
    return false;
  }
  for (const json& r : j["at_range"]) {
    extrinsic::RangeAccuracy v;
    if (!r.is_object() || !number(r, "range", &v.range) || !number(r, "image_px", &v.image_px) ||
        !number(r, "ray", &v.ray_m)) {
      if (error->empty()) *error = "'accuracy.at_range' should hold mappings";
      return false;
    }
    a->ranges.push_back(v);
  }
  return true;
}

// A result's parameters are a dozen; more is not a result's (a file's damage, or a bomb).
constexpr size_t kMaxParameterSettings = 1000;

}  // namespace

ordered_json ParameterSettingsToTree(const std::vector<ParameterSetting>& settings) {
  ordered_json j = ordered_json::object();
  // A whole number below this is written as one (a count reads as 2, not 2.0).
  constexpr double kMaxWrittenWhole = 1e15;
  for (const ParameterSetting& s : settings) {
    const double* v = std::get_if<double>(&s.value);
    if (v && std::floor(*v) == *v && std::abs(*v) < kMaxWrittenWhole)
      j[s.key] = static_cast<long long>(*v);
    else
      std::visit([&](const auto& x) { j[s.key] = x; }, s.value);
  }
  return j;
}

std::optional<std::vector<ParameterSetting>> ParameterSettingsFromTree(const json& j,
                                                                       std::string* error,
                                                                       StatusCode* code) {
  if (!j.is_object() || j.size() > kMaxParameterSettings) {
    *error = "'parameters' should be a mapping of at most " +
             std::to_string(kMaxParameterSettings) + " keys";
    if (code) *code = j.is_object() ? StatusCode::kTooLarge : StatusCode::kBadValue;
    return std::nullopt;
  }
  std::vector<ParameterSetting> settings;
  for (const auto& [key, v] : j.items()) {
    if (v.is_boolean()) {
      settings.push_back({key, v.get<bool>()});
    } else if (v.is_number()) {
      settings.push_back({key, v.get<double>()});
    } else if (v.is_string()) {
      settings.push_back({key, v.get<std::string>()});
    } else {
      *error = "'parameters." + key + "' should be a number, true/false or a name";
      if (code) *code = StatusCode::kBadValue;
      return std::nullopt;
    }
  }
  return settings;
}

ordered_json ResultToTree(const CalibrationResult& r) {
  ordered_json j;
  j["format"] = kResultFormat;
  j["T_camera_lidar"] = MatrixRows(r.T_camera_lidar.Matrix());
  const Eigen::Vector3d& t = r.T_camera_lidar.translation();
  j["translation"] = {t.x(), t.y(), t.z()};
  const Eigen::Quaterniond& q = r.T_camera_lidar.rotation();
  j["quaternion_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
  if (r.covariance) {
    j["covariance"] = MatrixRows(*r.covariance);
    j["covariance_convention"] = kCovarianceConvention;
  }
  if (r.intrinsics) {
    const Intrinsics& k = *r.intrinsics;
    ordered_json in;
    in["model"] = ToString(r.camera_model);
    in["lens"] = ToString(k.lens);
    in["fx"] = k.fx;
    in["fy"] = k.fy;
    in["cx"] = k.cx;
    in["cy"] = k.cy;
    in["distortion"] = k.distortion;
    if (k.image_width > 0) in["image_width"] = k.image_width;
    if (k.image_height > 0) in["image_height"] = k.image_height;
    if (r.intrinsics_sigma) {
      const Eigen::Vector4d& sg = *r.intrinsics_sigma;
      in["sigma"] = {{"fx", sg(0)}, {"fy", sg(1)}, {"cx", sg(2)}, {"cy", sg(3)}};
      if (r.distortion_sigma) {
        in["sigma"]["k1"] = (*r.distortion_sigma)(0);
        in["sigma"]["k2"] = (*r.distortion_sigma)(1);
      }
    }
    j["intrinsics"] = in;
  }
  ordered_json poses = ordered_json::array();
  for (const PoseOutcome& p : r.poses) {
    ordered_json pj;
    pj["id"] = p.id;
    pj["used"] = p.used;
    pj["residual_rms"] = p.residual_rms;
    if (!p.reason.empty()) pj["reason"] = p.reason;
    if (!p.used) {
      pj["reason_code"] = ReasonName(p.code);
      if (!p.side.empty()) pj["reason_side"] = p.side;
    }
    poses.push_back(pj);
  }
  j["poses"] = poses;
  j["residual_rms"] = r.residual_rms;
  if (r.accuracy) j["accuracy"] = AccuracyToTree(*r.accuracy);
  if (!r.parameters.empty()) j["parameters"] = ParameterSettingsToTree(r.parameters);
  j["created"] = r.created.empty() ? NowIso8601() : r.created;
  j["software"] = r.software.empty() ? std::string(kSoftware) : r.software;
  return j;
}

ReasonCode ReasonCodeFromTree(const json& value) {
  if (!value.is_string()) return ReasonCode::kUnspecified;
  return ReasonFromName(value.get<std::string>()).value_or(ReasonCode::kUnspecified);
}

std::optional<CalibrationResult> ResultFromTree(const json& j, std::string* error,
                                                StatusCode* code) {
  StatusCode unused = StatusCode::kOk;
  if (!code) code = &unused;
  // A refusal of the kind given (ReadMatrix and ReadNumber refuse values of the wrong type).
  auto fail = [code](StatusCode kind) {
    *code = kind;
    return std::nullopt;
  };
  if (!j.is_object()) {
    *error = "not a ringcal result (the top level is not a mapping)";
    return fail(StatusCode::kMalformed);
  }
  if (!j.contains("format") || !j["format"].is_string()) {
    *error = "key 'format' is missing (expected '" + std::string(kResultFormat) + "')";
    return fail(StatusCode::kNotFound);
  }
  if (j["format"].get<std::string>() != kResultFormat) {
    *error = "format is '" + j["format"].get<std::string>() + "', this ringcal reads '" +
             kResultFormat + "'";
    return fail(StatusCode::kUnsupported);
  }
  CalibrationResult r;
  if (!j.contains("T_camera_lidar")) {
    *error = "key 'T_camera_lidar' is missing";
    return fail(StatusCode::kNotFound);
  }
  Eigen::Matrix4d m;
  if (!ReadMatrix<4, 4>(j["T_camera_lidar"], "T_camera_lidar", &m, error))
    return fail(StatusCode::kBadValue);
  auto T = Rigid3::FromMatrix(m, kReadTolerance);
  if (!T) {
    *error = "'T_camera_lidar': " + T.message();
    return fail(T.code());
  }
  // A rig's sensors are metres apart; a translation beyond this makes the inverse overflow.
  constexpr double kMaxRigTranslationM = 1e4;
  if (T->translation().cwiseAbs().maxCoeff() > kMaxRigTranslationM) {
    *error = "'T_camera_lidar': a translation of more than " +
             std::to_string(static_cast<int>(kMaxRigTranslationM)) + " m is not a sensor rig's";
    return fail(StatusCode::kBadValue);
  }
  r.T_camera_lidar = *T;

  // translation and quaternion_xyzw are redundant copies; when present they must agree.
  if (j.contains("translation")) {
    Eigen::Matrix<double, 1, 3> tr;
    if (!ReadMatrix<1, 3>(json::array({j["translation"]}), "translation", &tr, error))
      return fail(StatusCode::kBadValue);
    if ((tr.transpose() - r.T_camera_lidar.translation()).norm() > kReadTolerance) {
      *error = "'translation' disagrees with the last column of 'T_camera_lidar'";
      return fail(StatusCode::kInconsistent);
    }
  }
  if (j.contains("quaternion_xyzw")) {
    Eigen::Matrix<double, 1, 4> qv;
    if (!ReadMatrix<1, 4>(json::array({j["quaternion_xyzw"]}), "quaternion_xyzw", &qv, error))
      return fail(StatusCode::kBadValue);
    const Eigen::Quaterniond q(qv(3), qv(0), qv(1), qv(2));
    if (std::abs(q.norm() - 1.0) > kReadTolerance ||
        q.normalized().angularDistance(r.T_camera_lidar.rotation()) > kReadTolerance) {
      *error = "'quaternion_xyzw' disagrees with the rotation of 'T_camera_lidar'";
      return fail(StatusCode::kInconsistent);
    }
  }
  if (j.contains("covariance") && !j["covariance"].is_null()) {
    Eigen::Matrix<double, 6, 6> c;
    if (!ReadMatrix<6, 6>(j["covariance"], "covariance", &c, error))
      return fail(StatusCode::kBadValue);
    r.covariance = c;
  }
  if (j.contains("intrinsics") && !j["intrinsics"].is_null()) {
    const json& in = j["intrinsics"];
    if (!in.is_object()) {
      *error = "'intrinsics' should be a mapping";
      return fail(StatusCode::kBadValue);
    }
    Intrinsics k;
    for (auto [key, out] : {std::pair{"fx", &k.fx}, {"fy", &k.fy}, {"cx", &k.cx}, {"cy", &k.cy}})
      if (!ReadNumber(in, key, out, error)) return fail(StatusCode::kBadValue);
    if (in.contains("model")) {
      const auto model = in["model"].is_string()
                             ? IntrinsicsSourceFromString(in["model"].get<std::string>())
                             : std::nullopt;
      if (!model) {
        *error = "'intrinsics.model' should be one of given, one-focal, two-focal, joint";
        return fail(StatusCode::kBadValue);
      }
      r.camera_model = *model;
    }
    if (in.contains("lens")) {
      const auto lens = in["lens"].is_string() ? LensModelFromString(in["lens"].get<std::string>())
                                               : std::nullopt;
      if (!lens) {
        *error = "'intrinsics.lens' should be pinhole or fisheye";
        return fail(StatusCode::kBadValue);
      }
      k.lens = *lens;
    }
    if (in.contains("distortion")) {
      if (!in["distortion"].is_array()) {
        *error = "'intrinsics.distortion' should be a list of numbers";
        return fail(StatusCode::kBadValue);
      }
      for (const json& v : in["distortion"]) {
        if (!v.is_number()) {
          *error = "'intrinsics.distortion' should be a list of numbers";
          return fail(StatusCode::kBadValue);
        }
        k.distortion.push_back(v.get<double>());
      }
    }
    for (auto [key, out] :
         {std::pair{"image_width", &k.image_width}, {"image_height", &k.image_height}}) {
      if (!in.contains(key)) continue;
      if (!in[key].is_number_integer()) {
        *error = std::string("'intrinsics.") + key + "' should be a whole number";
        return fail(StatusCode::kBadValue);
      }
      *out = in[key].get<int>();
    }
    if (in.contains("sigma")) {
      const json& sg = in["sigma"];
      if (!sg.is_object()) {
        *error = "'intrinsics.sigma' should be a mapping of fx, fy, cx, cy";
        return fail(StatusCode::kBadValue);
      }
      Eigen::Vector4d v = Eigen::Vector4d::Zero();
      for (auto [key, out] : {std::pair{"fx", &v(0)}, {"fy", &v(1)}, {"cx", &v(2)}, {"cy", &v(3)}})
        if (!ReadNumber(sg, key, out, error)) return fail(StatusCode::kBadValue);
      if (!(v.minCoeff() >= 0)) {
        *error = "'intrinsics.sigma' values should be 0 or more";
        return fail(StatusCode::kBadValue);
      }
      r.intrinsics_sigma = v;
      if (sg.contains("k1") || sg.contains("k2")) {
        Eigen::Vector2d d = Eigen::Vector2d::Zero();
        for (auto [key, out] : {std::pair{"k1", &d(0)}, {"k2", &d(1)}})
          if (sg.contains(key) && !ReadNumber(sg, key, out, error))
            return fail(StatusCode::kBadValue);
        if (!(d.minCoeff() >= 0)) {
          *error = "'intrinsics.sigma' values should be 0 or more";
          return fail(StatusCode::kBadValue);
        }
        r.distortion_sigma = d;
      }
    }
    std::string why;
    if (!k.Check(&why)) {
      *error = "'intrinsics': " + why;
      return fail(StatusCode::kBadValue);
    }
    r.intrinsics = k;
  }
  if (j.contains("poses")) {
    if (!j["poses"].is_array()) {
      *error = "'poses' should be a list";
      return fail(StatusCode::kBadValue);
    }
    for (const json& pj : j["poses"]) {
      if (!pj.is_object() || !pj.contains("id") || !pj["id"].is_string()) {
        *error = "every entry of 'poses' needs a string 'id'";
        return fail(pj.is_object() && !pj.contains("id") ? StatusCode::kNotFound
                                                         : StatusCode::kBadValue);
      }
      PoseOutcome p;
      p.id = pj["id"].get<std::string>();
      if (pj.contains("used")) {
        if (!pj["used"].is_boolean()) {
          *error = "pose '" + p.id + "': 'used' should be true or false";
          return fail(StatusCode::kBadValue);
        }
        p.used = pj["used"].get<bool>();
      }
      if (!ReadNumber(pj, "residual_rms", &p.residual_rms, error)) {
        *error = "pose '" + p.id + "': " + *error;
        return fail(StatusCode::kBadValue);
      }
      if (pj.contains("reason") && pj["reason"].is_string())
        p.reason = pj["reason"].get<std::string>();
      // Codes came after the words: a file without one, or with one this version does not
      // know, reads as unspecified rather than refused.
      p.code = p.used ? ReasonCode::kOk : ReasonCode::kUnspecified;
      if (!p.used) p.code = ReasonCodeFromTree(pj.value("reason_code", json()));
      if (!p.used && pj.contains("reason_side") && pj["reason_side"].is_string())
        p.side = ShownText(pj["reason_side"].get<std::string>());
      r.poses.push_back(p);
    }
  }
  if (!ReadNumber(j, "residual_rms", &r.residual_rms, error)) return fail(StatusCode::kBadValue);
  if (j.contains("accuracy")) {
    extrinsic::Accuracy a;
    if (!AccuracyFromTree(j["accuracy"], &a, error, code)) return std::nullopt;
    r.accuracy = a;
  }
  if (j.contains("parameters")) {
    auto settings = ParameterSettingsFromTree(j["parameters"], error, code);
    if (!settings) return std::nullopt;
    r.parameters = std::move(*settings);
  }
  if (j.contains("created") && j["created"].is_string())
    r.created = j["created"].get<std::string>();
  if (j.contains("software") && j["software"].is_string())
    r.software = j["software"].get<std::string>();
  return r;
}

}  // namespace ringcal
