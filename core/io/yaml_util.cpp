#include "io/yaml_util.h"

#include "common/text_limits.h"

namespace ringcal::yaml {

YAML::Node Parse(const std::string& text, std::string* error, StatusCode* code) {
  if (const std::string deep = CheckTextNesting(text); !deep.empty()) {
    *error = "not read: " + deep;
    *code = StatusCode::kTooLarge;
    return YAML::Node();
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    *error = "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")";
  } catch (const YAML::Exception& e) {
    *error = std::string("not valid YAML: ") + e.what();
  }
  *code = StatusCode::kMalformed;
  return YAML::Node();
}

void WarnUnknownKeys(const YAML::Node& map, const std::set<std::string>& known,
                     const std::string& prefix, std::vector<std::string>* warnings) {
  if (!map.IsMap()) return;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (!known.count(key)) warnings->push_back("unknown key '" + prefix + key + "' ignored");
  }
}

}  // namespace ringcal::yaml
