#include "pipeline/session_file.h"

#include <nlohmann/json.hpp>

#include "common/files.h"
#include "io/result_json.h"

namespace ringcal::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

Status WriteSessionFile(const SessionFile& s, const fs::path& path) {
  ordered_json j;
  j["format"] = kSessionFormat;
  const fs::path base = fs::absolute(path).parent_path();
  j["dataset"] = fs::absolute(s.dataset).lexically_relative(base).generic_string();
  ordered_json flags = ordered_json::object();
  for (const auto& [id, reason] : s.rejected) flags[id] = reason;
  j["rejected"] = flags;
  j["method"] = extrinsic::ToString(s.method);
  if (s.result) j["result"] = ResultToTree(*s.result);
  return WriteFileAtomically(path, j.dump(2) + "\n");
}

StatusOr<SessionFile> ReadSessionFile(const fs::path& path) {
  auto text = ReadFileBytes(path);
  if (!text) return text.status();
  json j;
  try {
    j = json::parse(*text);
  } catch (const json::parse_error& e) {
    return Status::Error(FileError(path, std::string("not valid JSON: ") + e.what()));
  }
  auto error = [&](const std::string& why) { return Status::Error(FileError(path, why)); };
  if (!j.is_object() || !j.contains("format") || j["format"] != kSessionFormat)
    return error(std::string("not a ringcal session (format ") + kSessionFormat + " expected)");
  if (!j.contains("dataset") || !j["dataset"].is_string()) return error("key 'dataset' is missing");
  SessionFile s;
  s.dataset = fs::absolute(path).parent_path() / j["dataset"].get<std::string>();
  if (j.contains("rejected")) {
    if (!j["rejected"].is_object()) return error("'rejected' should map pose ids to reasons");
    for (auto it = j["rejected"].begin(); it != j["rejected"].end(); ++it)
      s.rejected[it.key()] = it->is_string() ? it->get<std::string>() : "rejected by the operator";
  }
  if (j.contains("method")) {
    const auto m = j["method"].is_string()
                       ? extrinsic::MethodFromString(j["method"].get<std::string>())
                       : std::nullopt;
    if (!m) return error("'method' should be refine, arun or icp");
    s.method = *m;
  }
  if (j.contains("result") && !j["result"].is_null()) {
    std::string why;
    auto r = ResultFromTree(j["result"], &why);
    if (!r) return error("'result': " + why);
    s.result = *r;
  }
  return s;
}

}  // namespace ringcal::pipeline
