#include "pipeline/session_file.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "common/files.h"
#include "common/text_limits.h"
#include "io/result_json.h"
#include "pipeline/parameters.h"
#include "pipeline/summary_json.h"

namespace ringcal::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// The "parameters" object: every key optional, each checked by the registry for its type and
// range. Files from before principal_point_x and _y kept the held point as principal_point_value,
// [x, y].
Status ReadParameters(json p, SessionOptions* o) {
  if (p.contains("principal_point_value")) {
    const json v = p["principal_point_value"];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      return Status::Error(StatusCode::kBadValue,
                           "'principal_point_value' should be [x, y] in pixels");
    p["principal_point_x"] = v[0];
    p["principal_point_y"] = v[1];
    p.erase("principal_point_value");
  }
  if (p.contains("principal_point") && p["principal_point"] == ToString(PrincipalPoint::kValue) &&
      !(p.contains("principal_point_x") && p.contains("principal_point_y")))
    return Status::Error(StatusCode::kBadValue,
                         "'principal_point' is value: 'principal_point_x' and 'principal_point_y' "
                         "should say where, px");
  std::string why;
  StatusCode code = StatusCode::kBadValue;
  auto settings = ParameterSettingsFromTree(p, &why, &code);
  if (!settings) return Status::Error(code, why);
  return ApplyParameterSettings(*settings, o);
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
  j["parameters"] = ParameterSettingsToTree(ParameterSettings(s.options));
  if (s.result) j["result"] = ResultToTree(*s.result);
  if (s.result && s.summary) j["summary"] = SummaryToTree(*s.summary);
  return WriteFileAtomically(path, j.dump(2) + "\n");
}

StatusOr<SessionFile> ReadSessionFile(const fs::path& path) {
  auto text = ReadFileBytes(path);
  if (!text) return text.status();
  if (const std::string deep = CheckTextNesting(*text); !deep.empty())
    return Status::Error(StatusCode::kTooLarge, FileError(path, "not read: " + deep));
  json j;
  try {
    j = json::parse(*text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    return Status::Error(StatusCode::kMalformed,
                         FileError(path, std::string("not valid JSON: ") + e.what()));
  }
  auto error = [&](StatusCode code, const std::string& why) {
    return Status::Error(code, FileError(path, why));
  };
  if (!j.is_object() || !j.contains("format") || j["format"] != kSessionFormat)
    return error(StatusCode::kUnsupported,
                 std::string("not a ringcal session (format ") + kSessionFormat + " expected)");
  if (!j.contains("dataset") || !j["dataset"].is_string())
    return error(StatusCode::kNotFound, "key 'dataset' is missing");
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
    if (!j["rejected"].is_object())
      return error(StatusCode::kBadValue, "'rejected' should map pose ids to reasons");
    for (auto it = j["rejected"].begin(); it != j["rejected"].end(); ++it)
      s.rejected[it.key()] = it->is_string() ? it->get<std::string>() : kRejectedByOperator;
  }
  if (j.contains("image_roi")) {
    if (!j["image_roi"].is_object())
      return error(StatusCode::kBadValue,
                   "'image_roi' should map pose ids to [x, y, width, height] or null");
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
        return error(StatusCode::kBadValue, "'image_roi' of pose '" + it.key() + "' " + why);
      s.image_rois[it.key()] = r;
    }
  }
  if (j.contains("lidar_roi")) {
    if (!j["lidar_roi"].is_object())
      return error(StatusCode::kBadValue,
                   "'lidar_roi' should map pose ids to {min: [x, y, z], max: [x, y, z]} or null");
    for (auto it = j["lidar_roi"].begin(); it != j["lidar_roi"].end(); ++it) {
      if (it->is_null()) {
        s.lidar_rois[it.key()] = std::nullopt;
        continue;
      }
      LidarBox box;
      std::string why;
      if (!ParseLidarBox(Corner(*it, "min"), Corner(*it, "max"), &box, &why))
        return error(StatusCode::kBadValue, "'lidar_roi' of pose '" + it.key() + "' " + why);
      s.lidar_rois[it.key()] = box;
    }
  }
  if (j.contains("method")) {  // files from before it was among the parameters
    const auto m = j["method"].is_string()
                       ? extrinsic::MethodFromString(j["method"].get<std::string>())
                       : std::nullopt;
    if (!m) return error(StatusCode::kBadValue, "'method' should be refine, arun or icp");
    s.options.solver.method = *m;
  }
  if (j.contains("parameters")) {
    const json& p = j["parameters"];
    if (!p.is_object()) return error(StatusCode::kBadValue, "'parameters' should be an object");
    if (const Status st = ReadParameters(p, &s.options); !st.ok())
      return error(st.code(), "'parameters': " + st.message());
  }
  if (j.contains("result") && !j["result"].is_null()) {
    std::string why;
    StatusCode code = StatusCode::kBadValue;
    auto r = ResultFromTree(j["result"], &why, &code);
    if (!r) return error(code, "'result': " + why);
    s.result = *r;
  }
  if (s.result && j.contains("summary") && !j["summary"].is_null()) {
    std::string why;
    s.summary = SummaryFromTree(j["summary"], &why);
    if (!s.summary) return error(StatusCode::kBadValue, "'summary': " + why);
  }
  return s;
}

namespace {

void LeftOut(const std::string& id, const char* what, std::vector<std::string>* warnings) {
  if (warnings)
    warnings->push_back("the session's " + std::string(what) + " of pose '" + id +
                        "' is left out: the dataset has no such pose");
}

}  // namespace

void PutSessionRegions(const std::map<std::string, std::optional<ImageRoi>>& image_rois,
                       const std::map<std::string, std::optional<LidarBox>>& lidar_rois,
                       Dataset* dataset, std::vector<std::string>* warnings) {
  for (const auto& [id, roi] : image_rois) {
    if (PoseEntry* p = dataset->FindPose(id))
      p->image_roi = roi;
    else
      LeftOut(id, "image region", warnings);
  }
  for (const auto& [id, box] : lidar_rois) {
    if (PoseEntry* p = dataset->FindPose(id))
      p->lidar_roi = box;
    else
      LeftOut(id, "lidar box", warnings);
  }
}

void RejectAsSaved(const std::map<std::string, std::string>& rejected, Session* session,
                   std::vector<std::string>* warnings) {
  for (const auto& [id, reason] : rejected)
    if (!session->Reject(id, reason)) LeftOut(id, "rejection", warnings);
}

std::optional<extrinsic::CalibrateSummary> SavedSummary(const SessionFile& file) {
  if (!file.result) return std::nullopt;
  extrinsic::CalibrateSummary s;
  if (file.summary) {
    s = *file.summary;
  } else {
    for (const PoseOutcome& o : file.result->poses) {
      extrinsic::PoseVerdict v;
      static_cast<PoseOutcome&>(v) = o;
      s.poses.push_back(v);
    }
    s.residual_rms = file.result->residual_rms;
  }
  s.outcome = extrinsic::CalibrateSummary::Outcome::kOk;
  s.code = ReasonCode::kOk;
  s.T_camera_lidar = file.result->T_camera_lidar;
  s.covariance = file.result->covariance;
  return s;
}

StatusOr<Session> OpenSessionFile(const SessionFile& file, const fs::path& intrinsics_file,
                                  const SessionOptions& options,
                                  std::vector<std::string>* warnings) {
  std::error_code ec;
  if (!fs::exists(file.dataset, ec))
    return Status::Error(StatusCode::kNotFound,
                         FileError(file.dataset, "the session's dataset is not there"));
  auto dataset = OpenDataset(file.dataset, warnings);
  if (!dataset) return dataset.status();
  PutSessionRegions(file.image_rois, file.lidar_rois, &*dataset, warnings);
  auto session = Session::FromDataset(std::move(*dataset), intrinsics_file, options);
  if (!session) return session;
  RejectAsSaved(file.rejected, &*session, warnings);
  return session;
}

}  // namespace ringcal::pipeline
