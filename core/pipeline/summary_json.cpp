#include "pipeline/summary_json.h"

#include <cmath>
#include <limits>

#include "io/result_json.h"

namespace ringcal::pipeline {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// Largest shift, residual or angle a summary holds: a solve that moved a transform 10 km is no
// rig's, and a bigger number in a session file is damage.
constexpr double kMaxSummaryValue = 1e4;  // m or rad

bool Number(const json& j, const char* key, double* out, std::string* why) {
  if (!j.contains(key)) return true;
  if (!j[key].is_number() || !std::isfinite(j[key].get<double>()) ||
      std::abs(j[key].get<double>()) > kMaxSummaryValue) {
    *why = std::string("'") + key + "' should be a finite number";
    return false;
  }
  *out = j[key].get<double>();
  return true;
}

bool Text(const json& j, const char* key, std::string* out, std::string* why) {
  if (!j.contains(key)) return true;
  if (!j[key].is_string()) {
    *why = std::string("'") + key + "' should be a string";
    return false;
  }
  *out = j[key].get<std::string>();
  return true;
}

bool Flag(const json& j, const char* key, bool* out, std::string* why) {
  if (!j.contains(key)) return true;
  if (!j[key].is_boolean()) {
    *why = std::string("'") + key + "' should be true or false";
    return false;
  }
  *out = j[key].get<bool>();
  return true;
}

bool Vector(const json& j, const char* key, Eigen::Vector3d* out, std::string* why) {
  if (!j.contains(key)) return true;
  const json& v = j[key];
  bool ok = v.is_array() && v.size() == 3;
  for (size_t i = 0; ok && i < 3; ++i) {
    ok = v[i].is_number() && std::isfinite(v[i].get<double>()) &&
         std::abs(v[i].get<double>()) <= kMaxSummaryValue;
    if (ok) (*out)(static_cast<int>(i)) = v[i].get<double>();
  }
  if (!ok) *why = std::string("'") + key + "' should be 3 finite numbers";
  return ok;
}

ordered_json Array(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

ordered_json NextPoseToTree(const extrinsic::NextPoseHint& h) {
  ordered_json j;
  j["axis"] = h.axis;
  j["sigma_now"] = h.sigma_now;
  j["sigma_after"] = h.sigma_after;
  j["centre"] = Array(h.centre);
  j["distance"] = h.distance;
  j["bearing"] = h.bearing;
  j["height"] = h.height;
  j["yaw"] = h.yaw;
  j["pitch"] = h.pitch;
  return j;
}

std::optional<extrinsic::NextPoseHint> NextPoseFromTree(const json& j, std::string* why) {
  extrinsic::NextPoseHint h;
  double axis = 0;
  if (!j.is_object() || !Number(j, "axis", &axis, why) ||
      !Number(j, "sigma_now", &h.sigma_now, why) ||
      !Number(j, "sigma_after", &h.sigma_after, why) || !Vector(j, "centre", &h.centre, why) ||
      !Number(j, "distance", &h.distance, why) || !Number(j, "bearing", &h.bearing, why) ||
      !Number(j, "height", &h.height, why) || !Number(j, "yaw", &h.yaw, why) ||
      !Number(j, "pitch", &h.pitch, why)) {
    *why = "'next_pose': " + (why->empty() ? std::string("should be an object") : *why);
    return std::nullopt;
  }
  if (axis < 0 || axis > 2) {
    *why = "'next_pose': 'axis' should be 0, 1 or 2";
    return std::nullopt;
  }
  h.axis = static_cast<int>(axis);
  return h;
}

}  // namespace

ordered_json SummaryToTree(const extrinsic::CalibrateSummary& s) {
  ordered_json j;
  ordered_json poses = ordered_json::array();
  for (const extrinsic::PoseVerdict& v : s.poses) {
    ordered_json p;
    p["id"] = v.id;
    p["used"] = v.used;
    if (!v.reason.empty()) p["reason"] = v.reason;
    if (!v.used) p["reason_code"] = ReasonName(v.code);
    p["residual_rms"] = v.residual_rms;
    p["weight"] = v.weight;
    if (v.loo_computed) {
      p["loo_translation"] = v.loo_translation;
      p["loo_rotation"] = v.loo_rotation;
    }
    if (v.loo_prediction) {
      p["loo_predicted"] = Array(v.loo_prediction->predicted);
      p["measured"] = Array(v.loo_prediction->measured);
    }
    poses.push_back(p);
  }
  j["poses"] = poses;
  j["warnings"] = s.warnings;
  std::vector<std::string> codes;
  for (ReasonCode c : s.warning_codes) codes.push_back(ReasonName(c));
  j["warning_codes"] = codes;
  j["residual_rms"] = s.residual_rms;
  j["rounds"] = s.rounds;
  if (s.edge_offset) j["edge_offset"] = *s.edge_offset;
  if (s.hole_shrink) j["hole_shrink"] = *s.hole_shrink;
  if (s.next_pose) j["next_pose"] = NextPoseToTree(*s.next_pose);
  return j;
}

std::optional<extrinsic::CalibrateSummary> SummaryFromTree(const json& j, std::string* why) {
  if (!j.is_object()) {
    *why = "should be an object";
    return std::nullopt;
  }
  extrinsic::CalibrateSummary s;
  s.outcome = extrinsic::CalibrateSummary::Outcome::kOk;
  s.code = ReasonCode::kOk;
  if (j.contains("poses")) {
    if (!j["poses"].is_array()) {
      *why = "'poses' should be a list";
      return std::nullopt;
    }
    for (const json& p : j["poses"]) {
      extrinsic::PoseVerdict v;
      if (!p.is_object() || !p.contains("id") || !p["id"].is_string()) {
        *why = "'poses' should hold objects with an 'id'";
        return std::nullopt;
      }
      v.id = p["id"].get<std::string>();
      v.loo_computed = p.contains("loo_translation");
      if (!Flag(p, "used", &v.used, why) || !Text(p, "reason", &v.reason, why) ||
          !Number(p, "residual_rms", &v.residual_rms, why) ||
          !Number(p, "weight", &v.weight, why) ||
          !Number(p, "loo_translation", &v.loo_translation, why) ||
          !Number(p, "loo_rotation", &v.loo_rotation, why)) {
        *why = "pose '" + v.id + "': " + *why;
        return std::nullopt;
      }
      v.code = v.used ? ReasonCode::kOk : ReasonCode::kUnspecified;  // older files have none
      if (!v.used) v.code = ReasonCodeFromTree(p.value("reason_code", json()));
      if (p.contains("loo_predicted") && p.contains("measured")) {
        extrinsic::Prediction pr;
        if (!Vector(p, "loo_predicted", &pr.predicted, why) ||
            !Vector(p, "measured", &pr.measured, why)) {
          *why = "pose '" + v.id + "': " + *why;
          return std::nullopt;
        }
        v.loo_prediction = pr;
      }
      s.poses.push_back(v);
    }
  }
  if (j.contains("warnings")) {
    if (!j["warnings"].is_array()) {
      *why = "'warnings' should be a list of sentences";
      return std::nullopt;
    }
    for (const json& w : j["warnings"]) {
      if (!w.is_string()) {
        *why = "'warnings' should be a list of sentences";
        return std::nullopt;
      }
      s.warnings.push_back(w.get<std::string>());
    }
    // One code a warning; a file from before codes (or with a name this version does not know)
    // reads as unspecified.
    const bool coded = j.contains("warning_codes") && j["warning_codes"].is_array() &&
                       j["warning_codes"].size() == s.warnings.size();
    for (size_t i = 0; i < s.warnings.size(); ++i)
      s.warning_codes.push_back(coded ? ReasonCodeFromTree(j["warning_codes"][i])
                                      : ReasonCode::kUnspecified);
  }
  double rounds = 0, edge = NAN, hole = NAN;
  if (!Number(j, "residual_rms", &s.residual_rms, why) || !Number(j, "rounds", &rounds, why) ||
      !Number(j, "edge_offset", &edge, why) || !Number(j, "hole_shrink", &hole, why))
    return std::nullopt;
  if (!(rounds >= 0 && rounds <= std::numeric_limits<int>::max() && rounds == std::floor(rounds))) {
    *why = "'rounds' should be a whole number of refinement rounds, from 0";
    return std::nullopt;
  }
  s.rounds = static_cast<int>(rounds);
  if (std::isfinite(edge)) s.edge_offset = edge;
  if (std::isfinite(hole)) s.hole_shrink = hole;
  if (j.contains("next_pose")) {
    s.next_pose = NextPoseFromTree(j["next_pose"], why);
    if (!s.next_pose) return std::nullopt;
  }
  return s;
}

}  // namespace ringcal::pipeline
