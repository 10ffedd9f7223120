// The per-pose detections as a JSON document (format ringcal-detections/1), what `ringcal
// detect` writes: for each pose the verdict, the lidar circle and the camera ring.
#pragma once

#include <string>

#include "pipeline/session.h"

namespace ringcal::pipeline {

inline constexpr const char* kDetectionsFormat = "ringcal-detections/1";

std::string DetectionsToJson(const Session& session);

}  // namespace ringcal::pipeline
