// Conversion between CalibrationResult and its JSON tree (shared by the JSON and YAML files).
#pragma once

#include <nlohmann/json.hpp>

#include "io/result.h"

namespace ringcal {

nlohmann::ordered_json ResultToTree(const CalibrationResult& result);
// *error gets the reason when the tree is not a valid result (the caller adds the file name).
std::optional<CalibrationResult> ResultFromTree(const nlohmann::json& tree, std::string* error);

}  // namespace ringcal
