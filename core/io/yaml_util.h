// Typed look-ups in yaml-cpp nodes that report, instead of throwing, what is wrong with a key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/status.h"

namespace ringcal::yaml {

// Reads node as T. On a wrong type, sets *error to "key 'where' should be <what>" and returns
// nullopt. A null/absent node returns nullopt without an error.
template <typename T>
std::optional<T> Get(const YAML::Node& node, const std::string& where, const char* what,
                     std::string* error) {
  if (!node.IsDefined() || node.IsNull()) return std::nullopt;
  if (!node.IsScalar()) {
    if (error->empty()) *error = "key '" + where + "' should be " + what;
    return std::nullopt;
  }
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    if (error->empty())
      *error = "key '" + where + "' should be " + what + ", not '" + node.Scalar() + "'";
    return std::nullopt;
  }
}

// Appends "unknown key '<prefix><key>' ignored" to *warnings for each key of the mapping `map`
// not in `known` (nothing for a node that is not a mapping).
void WarnUnknownKeys(const YAML::Node& map, const std::set<std::string>& known,
                     const std::string& prefix, std::vector<std::string>* warnings);

// "line L, column C" of a node, for messages.
inline std::string Where(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}

// Parses a whole YAML document from text; on a syntax error (kMalformed), or brackets nested
// deeper than kMaxTextNesting (common/text_limits.h, kTooLarge), returns a null node and sets
// *error to the reason and *code to its kind.
YAML::Node Parse(const std::string& text, std::string* error, StatusCode* code);

}  // namespace ringcal::yaml
