// Result files: JSON through nlohmann-json; YAML through yaml-cpp, by way of the same JSON tree
// so that both spellings hold exactly the same keys.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <ctime>

#include "common/files.h"
#include "common/text_limits.h"
#include "io/result_json.h"
#include "io/yaml_util.h"

namespace ringcal {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// YAML scalars carry no type; plain ones are read as bool, null, integer or number when they
// spell one, quoted ones stay strings. Aliases share nodes: a recursive one (&x [*x]) is a cycle,
// and a few hundred bytes of nested ones ("billion laughs") expand to billions of nodes, so the
// walk stops kMaxTextNesting levels deep and after kMaxYamlNodes nodes (a result has about 100).
constexpr long kMaxYamlNodes = 100000;

struct YamlWalk {
  long budget = kMaxYamlNodes;
  std::string error;
};

json YamlToJson(const YAML::Node& node, YamlWalk* walk, size_t depth = 0) {
  if (!walk->error.empty()) return nullptr;
  if (depth > kMaxTextNesting || --walk->budget < 0) {
    walk->error =
        depth > kMaxTextNesting
            ? "nested deeper than " + std::to_string(kMaxTextNesting) +
                  " levels (a recursive alias?)"
            : "more than " + std::to_string(kMaxYamlNodes) + " values (aliases expanding?)";
    return nullptr;
  }
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      json a = json::array();
      for (const auto& item : node) a.push_back(YamlToJson(item, walk, depth + 1));
      return a;
    }
    case YAML::NodeType::Map: {
      json o = json::object();
      for (const auto& kv : node)
        o[kv.first.IsScalar() ? kv.first.Scalar() : "?"] = YamlToJson(kv.second, walk, depth + 1);
      return o;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() == "!") return s;  // quoted
      if (s == "true" || s == "True") return true;
      if (s == "false" || s == "False") return false;
      if (s == "~" || s == "null") return nullptr;
      try {
        size_t used = 0;
        const long long i = std::stoll(s, &used);
        if (used == s.size()) return i;
      } catch (const std::exception&) {
      }
      try {
        size_t used = 0;
        const double d = std::stod(s, &used);
        if (used == s.size()) return d;
      } catch (const std::exception&) {
      }
      if (s == ".nan" || s == ".NaN" || s == ".inf" || s == "-.inf") return NAN;
      return s;
    }
    default:
      return nullptr;
  }
}

void EmitJson(YAML::Emitter& out, const ordered_json& j, bool flow) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      // Numeric lists (vectors, matrix rows) read best on one line.
      const bool numeric_list =
          it->is_array() && !it->empty() && ((*it)[0].is_number() || (*it)[0].is_array());
      EmitJson(out, *it, numeric_list);
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    if (flow) {
      out << YAML::Flow;
    }
    out << YAML::BeginSeq;
    for (const auto& item : j) EmitJson(out, item, flow || item.is_array());
    out << YAML::EndSeq;
  } else if (j.is_string()) {
    out << YAML::DoubleQuoted << j.get<std::string>();
  } else if (j.is_boolean()) {
    out << (j.get<bool>() ? "true" : "false");
  } else if (j.is_number_integer()) {
    out << j.get<long long>();
  } else if (j.is_number()) {
    out << j.get<double>();
  } else {
    out << YAML::Null;
  }
}

bool IsYaml(const fs::path& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

std::string NowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

std::string ResultToJson(const CalibrationResult& result) {
  return ResultToTree(result).dump(2) + "\n";
}

std::string ResultToYaml(const CalibrationResult& result) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  EmitJson(out, ResultToTree(result), false);
  return "# ringcal calibration result. T_camera_lidar maps lidar points into the camera frame:\n"
         "# p_camera = R * p_lidar + t.\n" +
         std::string(out.c_str()) + "\n";
}

StatusOr<CalibrationResult> ReadResult(const fs::path& path) {
  auto text = ReadFileBytes(path);
  if (!text) return text.status();
  if (text->empty())
    return Status::Error(StatusCode::kMalformed, FileError(path, "the file is empty"));
  json tree;
  if (IsYaml(path)) {
    std::string err;
    StatusCode code = StatusCode::kMalformed;
    const YAML::Node doc = yaml::Parse(*text, &err, &code);
    if (!err.empty()) return Status::Error(code, FileError(path, err));
    YamlWalk walk;
    tree = YamlToJson(doc, &walk);
    if (!walk.error.empty())  // too deep, or too many values
      return Status::Error(StatusCode::kTooLarge, FileError(path, "not read: " + walk.error));
  } else {
    if (const std::string deep = CheckTextNesting(*text); !deep.empty())
      return Status::Error(StatusCode::kTooLarge, FileError(path, "not read: " + deep));
    try {
      tree = json::parse(*text);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
      return Status::Error(StatusCode::kMalformed,
                           FileError(path, std::string("not valid JSON: ") + e.what()));
    }
  }
  std::string err;
  StatusCode code = StatusCode::kBadValue;
  auto result = ResultFromTree(tree, &err, &code);
  if (!result) return Status::Error(code, FileError(path, err));
  return *result;
}

StatusOr<std::string> ResultFileText(const CalibrationResult& result, const fs::path& path) {
  const std::string ext = LowerExtension(path);
  if (ext != ".json" && !IsYaml(path))
    return Status::Error(StatusCode::kBadValue,
                         FileError(path, "the result file must end in .json, .yaml or .yml"));
  if (!result.T_camera_lidar.IsFinite())
    return Status::Error(StatusCode::kBadValue,
                         FileError(path, "not written: the transform is not finite"));
  return IsYaml(path) ? ResultToYaml(result) : ResultToJson(result);
}

Status WriteResult(const CalibrationResult& result, const fs::path& path) {
  auto text = ResultFileText(result, path);
  if (!text) return text.status();
  return WriteFileAtomically(path, *text);
}

}  // namespace ringcal
