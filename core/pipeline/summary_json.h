// The solver's summary of a result as JSON — each pose's verdict with its leave-one-out shift,
// the warnings, the lidar's edge offset and hole shrink — for the session file, so a session
// reopened shows the same summary, chart and warnings as when it was saved.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "extrinsic/calibrate.h"

namespace ringcal::pipeline {

nlohmann::ordered_json SummaryToTree(const extrinsic::CalibrateSummary& summary);
// The summary of a tree SummaryToTree wrote; nullopt with *why on anything else (every number
// checked finite and in range, every string a string). The transform and its covariance are the
// result's, not read back here.
std::optional<extrinsic::CalibrateSummary> SummaryFromTree(const nlohmann::json& tree,
                                                           std::string* why);

}  // namespace ringcal::pipeline
