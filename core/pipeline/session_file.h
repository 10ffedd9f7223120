// The workbench's session file (`.ringcal`, JSON, format ringcal-session/1): the dataset (path
// relative to the session file), the operator's accept/reject flags with reasons, the solver
// method and the last result. Written atomically.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "common/status.h"
#include "extrinsic/calibrate.h"
#include "io/result.h"

namespace ringcal::pipeline {

inline constexpr const char* kSessionFormat = "ringcal-session/1";

struct SessionFile {
  std::filesystem::path dataset;                // absolute once read
  std::map<std::string, std::string> rejected;  // pose id -> reason
  extrinsic::Method method = extrinsic::Method::kRefine;
  std::optional<CalibrationResult> result;
};

Status WriteSessionFile(const SessionFile& session, const std::filesystem::path& path);
StatusOr<SessionFile> ReadSessionFile(const std::filesystem::path& path);

}  // namespace ringcal::pipeline
