#include "pipeline/session_file.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "common/files.h"
#include "common/text_limits.h"
#include "io/result_json.h"
#include "pipeline/summary_json.h"

namespace ringcal::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// The "parameters" object: every key optional, each checked for its type and range.
bool ReadParameters(const json& p, SessionOptions* o, std::string* why) {
  auto number = [&](const char* key, double lo, double hi, double* out) {
    if (!p.contains(key)) return true;
    if (!p[key].is_number() || !(p[key].get<double>() >= lo && p[key].get<double>() <= hi)) {
      *why = std::string("'") + key + "' should be a number from " + std::to_string(lo) + " to " +
             std::to_string(hi);
      return false;
    }
    *out = p[key].get<double>();
    return true;
  };
  if (p.contains("camera_model")) {
    const std::string m = p["camera_model"].is_string() ? p["camera_model"].get<std::string>() : "";
    if (m == "auto") {
      o->camera_model.reset();
    } else if (auto model = IntrinsicsSourceFromString(m)) {
      o->camera_model = *model;
    } else {
      *why = "'camera_model' should be auto, given, joint, two-focal or one-focal";
      return false;
    }
  }
  if (p.contains("principal_point")) {
    bool found = false;
    for (PrincipalPoint pp : {PrincipalPoint::kAuto, PrincipalPoint::kFree, PrincipalPoint::kCentre,
                              PrincipalPoint::kGiven, PrincipalPoint::kValue})
      if (p["principal_point"] == ToString(pp)) o->principal_point = pp, found = true;
    if (!found) {
      *why = "'principal_point' should be auto, free, centre, given or value";
      return false;
    }
  }
  if (o->principal_point == PrincipalPoint::kValue) {
    const json& v = p.contains("principal_point_value") ? p["principal_point_value"] : json();
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      *why = "'principal_point_value' should be [x, y] in pixels";
      return false;
    }
    o->principal_point_value = Eigen::Vector2d(v[0].get<double>(), v[1].get<double>());
  }
  double layers = o->lidar.min_layers_on_hole;
  const bool ok = number("min_edge_coverage", 0, 1, &o->camera.min_edge_coverage) &&
                  number("max_edge_rms_px", 0, 100, &o->camera.max_edge_rms_px) &&
                  number("max_inner_radius_misfit", 0, 1, &o->camera.max_inner_radius_misfit) &&
                  number("min_layers_on_hole", 1, 1000, &layers) &&
                  number("max_radius_misfit", 0, 10, &o->lidar.max_radius_misfit) &&
                  number("max_border_rms", 0, 10, &o->lidar.max_border_rms) &&
                  number("outlier_floor", 0, 100, &o->solver.outlier_floor);
  if (!ok) return false;
  o->lidar.min_layers_on_hole = static_cast<int>(layers);
  if (p.contains("leave_one_out")) {
    if (!p["leave_one_out"].is_boolean()) {
      *why = "'leave_one_out' should be true or false";
      return false;
    }
    o->solver.leave_one_out = p["leave_one_out"].get<bool>();
  }
  return true;
}

// {"min": [x, y, z], "max": [x, y, z]}: the numbers under each key (ParseLidarBox checks them).
std::vector<double> Corner(const json& box, const char* key) {
  std::vector<double> v;
  if (box.is_object() && box.contains(key) && box[key].is_array())
    for (const json& x : box[key]) v.push_back(x.is_number() ? x.get<double>() : NAN);
  return v;
}

}  // namespace

Status WriteSessionFile(const SessionFile& s, const fs::path& path) {
  ordered_json j;
  j["format"] = kSessionFormat;
  const fs::path base = fs::absolute(path).parent_path();
  j["dataset"] = fs::absolute(s.dataset).lexically_relative(base).generic_string();
  // Where it was, for a session file copied elsewhere without its dataset.
  j["dataset_absolute"] = fs::absolute(s.dataset).lexically_normal().generic_string();
  ordered_json flags = ordered_json::object();
  for (const auto& [id, reason] : s.rejected) flags[id] = reason;
  j["rejected"] = flags;
  ordered_json rois = ordered_json::object();
  for (const auto& [id, r] : s.image_rois)
    rois[id] = r ? ordered_json{r->x, r->y, r->width, r->height} : ordered_json();
  j["image_roi"] = rois;
  ordered_json boxes = ordered_json::object();
  for (const auto& [id, b] : s.lidar_rois)
    boxes[id] = b ? ordered_json{{"min", b->min}, {"max", b->max}} : ordered_json();
  j["lidar_roi"] = boxes;
  const SessionOptions& o = s.options;
  j["method"] = extrinsic::ToString(o.solver.method);
  ordered_json p;
  p["camera_model"] = o.camera_model ? ToString(*o.camera_model) : "auto";
  p["principal_point"] = ToString(o.principal_point);
  if (o.principal_point == PrincipalPoint::kValue)
    p["principal_point_value"] = {o.principal_point_value.x(), o.principal_point_value.y()};
  p["min_edge_coverage"] = o.camera.min_edge_coverage;
  p["max_edge_rms_px"] = o.camera.max_edge_rms_px;
  p["max_inner_radius_misfit"] = o.camera.max_inner_radius_misfit;
  p["min_layers_on_hole"] = o.lidar.min_layers_on_hole;
  p["max_radius_misfit"] = o.lidar.max_radius_misfit;
  p["max_border_rms"] = o.lidar.max_border_rms;
  p["outlier_floor"] = o.solver.outlier_floor;
  p["leave_one_out"] = o.solver.leave_one_out;
  j["parameters"] = p;
  if (s.result) j["result"] = ResultToTree(*s.result);
  if (s.result && s.summary) j["summary"] = SummaryToTree(*s.summary);
  return WriteFileAtomically(path, j.dump(2) + "\n");
}

StatusOr<SessionFile> ReadSessionFile(const fs::path& path) {
  auto text = ReadFileBytes(path);
  if (!text) return text.status();
  if (const std::string deep = CheckTextNesting(*text); !deep.empty())
    return Status::Error(FileError(path, "not read: " + deep));
  json j;
  try {
    j = json::parse(*text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    return Status::Error(FileError(path, std::string("not valid JSON: ") + e.what()));
  }
  auto error = [&](const std::string& why) { return Status::Error(FileError(path, why)); };
  if (!j.is_object() || !j.contains("format") || j["format"] != kSessionFormat)
    return error(std::string("not a ringcal session (format ") + kSessionFormat + " expected)");
  if (!j.contains("dataset") || !j["dataset"].is_string()) return error("key 'dataset' is missing");
  SessionFile s;
  s.dataset =
      (fs::absolute(path).parent_path() / j["dataset"].get<std::string>()).lexically_normal();
  // A session file moved away from its dataset: the dataset where it was when saved, if it is
  // still there. When neither is, the caller says so (and the workbench asks where it is).
  std::error_code ec;
  if (!fs::exists(s.dataset, ec) && j.contains("dataset_absolute") &&
      j["dataset_absolute"].is_string()) {
    const fs::path before = fs::path(j["dataset_absolute"].get<std::string>()).lexically_normal();
    if (before.is_absolute() && fs::exists(before, ec)) s.dataset = before;
  }
  if (j.contains("rejected")) {
    if (!j["rejected"].is_object()) return error("'rejected' should map pose ids to reasons");
    for (auto it = j["rejected"].begin(); it != j["rejected"].end(); ++it)
      s.rejected[it.key()] = it->is_string() ? it->get<std::string>() : "rejected by the operator";
  }
  if (j.contains("image_roi")) {
    if (!j["image_roi"].is_object())
      return error("'image_roi' should map pose ids to [x, y, width, height] or null");
    for (auto it = j["image_roi"].begin(); it != j["image_roi"].end(); ++it) {
      if (it->is_null()) {
        s.image_rois[it.key()] = std::nullopt;
        continue;
      }
      std::vector<double> v;
      for (const json& x : it->is_array() ? *it : json::array())
        v.push_back(x.is_number() ? x.get<double>() : -1);
      ImageRoi r;
      std::string why;
      if (!ParseImageRoi(v, &r, &why))
        return error("'image_roi' of pose '" + it.key() + "' " + why);
      s.image_rois[it.key()] = r;
    }
  }
  if (j.contains("lidar_roi")) {
    if (!j["lidar_roi"].is_object())
      return error("'lidar_roi' should map pose ids to {min: [x, y, z], max: [x, y, z]} or null");
    for (auto it = j["lidar_roi"].begin(); it != j["lidar_roi"].end(); ++it) {
      if (it->is_null()) {
        s.lidar_rois[it.key()] = std::nullopt;
        continue;
      }
      LidarBox box;
      std::string why;
      if (!ParseLidarBox(Corner(*it, "min"), Corner(*it, "max"), &box, &why))
        return error("'lidar_roi' of pose '" + it.key() + "' " + why);
      s.lidar_rois[it.key()] = box;
    }
  }
  if (j.contains("method")) {
    const auto m = j["method"].is_string()
                       ? extrinsic::MethodFromString(j["method"].get<std::string>())
                       : std::nullopt;
    if (!m) return error("'method' should be refine, arun or icp");
    s.options.solver.method = *m;
  }
  if (j.contains("parameters")) {
    const json& p = j["parameters"];
    if (!p.is_object()) return error("'parameters' should be an object");
    std::string why;
    if (!ReadParameters(p, &s.options, &why)) return error("'parameters': " + why);
  }
  if (j.contains("result") && !j["result"].is_null()) {
    std::string why;
    auto r = ResultFromTree(j["result"], &why);
    if (!r) return error("'result': " + why);
    s.result = *r;
  }
  if (s.result && j.contains("summary") && !j["summary"].is_null()) {
    std::string why;
    s.summary = SummaryFromTree(j["summary"], &why);
    if (!s.summary) return error("'summary': " + why);
  }
  return s;
}

}  // namespace ringcal::pipeline
