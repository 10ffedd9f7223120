#include "pipeline/summary_json.h"

#include <cmath>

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

}  // namespace

ordered_json SummaryToTree(const extrinsic::CalibrateSummary& s) {
  ordered_json j;
  ordered_json poses = ordered_json::array();
  for (const extrinsic::PoseVerdict& v : s.poses) {
    ordered_json p;
    p["id"] = v.id;
    p["used"] = v.used;
    if (!v.reason.empty()) p["reason"] = v.reason;
    p["residual_rms"] = v.residual_rms;
    p["weight"] = v.weight;
    if (v.loo_computed) {
      p["loo_translation"] = v.loo_translation;
      p["loo_rotation"] = v.loo_rotation;
    }
    poses.push_back(p);
  }
  j["poses"] = poses;
  j["warnings"] = s.warnings;
  j["residual_rms"] = s.residual_rms;
  j["rounds"] = s.rounds;
  if (s.edge_offset) j["edge_offset"] = *s.edge_offset;
  if (s.hole_shrink) j["hole_shrink"] = *s.hole_shrink;
  return j;
}

std::optional<extrinsic::CalibrateSummary> SummaryFromTree(const json& j, std::string* why) {
  if (!j.is_object()) {
    *why = "should be an object";
    return std::nullopt;
  }
  extrinsic::CalibrateSummary s;
  s.outcome = extrinsic::CalibrateSummary::Outcome::kOk;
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
  }
  double rounds = 0, edge = NAN, hole = NAN;
  if (!Number(j, "residual_rms", &s.residual_rms, why) || !Number(j, "rounds", &rounds, why) ||
      !Number(j, "edge_offset", &edge, why) || !Number(j, "hole_shrink", &hole, why))
    return std::nullopt;
  s.rounds = static_cast<int>(rounds);
  if (std::isfinite(edge)) s.edge_offset = edge;
  if (std::isfinite(hole)) s.hole_shrink = hole;
  return s;
}

}  // namespace ringcal::pipeline
