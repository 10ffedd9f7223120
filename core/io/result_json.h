// Conversion between CalibrationResult and its JSON tree (shared by the JSON and YAML files).
#pragma once

#include <nlohmann/json.hpp>

#include "common/status.h"
#include "io/result.h"

namespace ringcal {

nlohmann::ordered_json ResultToTree(const CalibrationResult& result);
// *error gets the reason when the tree is not a valid result (the caller adds the file name),
// and *code, when given, its kind.
std::optional<CalibrationResult> ResultFromTree(const nlohmann::json& tree, std::string* error,
                                                StatusCode* code = nullptr);

// The reason code a file's value names (`reason_code`, `warning_codes`): unspecified when it is
// no string or names no code this version knows (a file from before codes, or from after).
ReasonCode ReasonCodeFromTree(const nlohmann::json& value);

// The "parameters" mapping of result and session files: each value a number, true/false or a
// name. What each key may hold is pipeline/parameters.h's to check. *code, when given, gets the
// kind of a refusal (kTooLarge for too many keys, kBadValue otherwise).
nlohmann::ordered_json ParameterSettingsToTree(const std::vector<ParameterSetting>& settings);
std::optional<std::vector<ParameterSetting>> ParameterSettingsFromTree(const nlohmann::json& tree,
                                                                       std::string* error,
                                                                       StatusCode* code = nullptr);

}  // namespace ringcal
