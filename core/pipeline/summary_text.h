// The readable summary of a calibration: the transform, its 1-sigma, and the pose table. The CLI
// prints it; the workbench shows it in its results panel.
#pragma once

#include <string>

#include "extrinsic/calibrate.h"
#include "io/result.h"

namespace ringcal::pipeline {

std::string FormatSummary(const extrinsic::CalibrateSummary& summary,
                          const CalibrationResult& result);

}  // namespace ringcal::pipeline
