// The calibration result ("the transform file"), format ringcal-result/1, written as JSON or
// YAML with the same keys (docs/formats.md). Ground truth from `ringcal simulate` uses it too.
#pragma once

#include <filesystem>
#include <string>

#include "common/status.h"
#include "domain/result.h"

namespace ringcal {

inline constexpr const char* kResultFormat = "ringcal-result/1";
// Reads a result file; the format is chosen by extension (.json, or .yaml/.yml).
StatusOr<CalibrationResult> ReadResult(const std::filesystem::path& path);
// The text of a result file for `path`; the format is chosen by its extension (.json, .yaml,
// .yml). Refused for another extension or a transform that is not finite.
StatusOr<std::string> ResultFileText(const CalibrationResult& result,
                                     const std::filesystem::path& path);
// Writes a result file atomically (ResultFileText).
Status WriteResult(const CalibrationResult& result, const std::filesystem::path& path);

// The same in memory, for previews and tests.
std::string ResultToJson(const CalibrationResult& result);
std::string ResultToYaml(const CalibrationResult& result);

// Current UTC time as ISO 8601 ("2026-12-13T10:57:47Z").
std::string NowIso8601();

}  // namespace ringcal
