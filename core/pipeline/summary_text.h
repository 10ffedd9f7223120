// The readable summary of a calibration: the transform, its 1-sigma, and the pose table. The CLI
// prints it; the workbench shows it in its results panel.
#pragma once

#include <string>

#include "camera/target_intrinsics.h"
#include "domain/result.h"
#include "extrinsic/calibrate.h"

namespace ringcal::pipeline {

// With `warnings`, the solver's warnings follow the table, a "warning: " line each (the
// workbench shows them apart). With `verdict_chars` above 0 a pose's reason is cut to that many
// characters, an ellipsis ending it (the workbench's dock; the pose table has the whole reason).
std::string FormatSummary(const extrinsic::CalibrateSummary& summary,
                          const CalibrationResult& result, bool warnings = true,
                          size_t verdict_chars = 0);

// The log's line for a solve: "solved from 6 of 8 poses (p03, p07 left out): residual 2.31 mm"
// (the poses the solver was given, those it used, and the residual over the used ones).
std::string SolvedLine(const extrinsic::CalibrateSummary& summary);

// The next-pose hint in one line: "a board at 3.3 m, 25 deg right, 0.08 m up, its face turned
// 30 deg to the right, tipped 20 deg back (camera y (down) 1-sigma 5.58 -> 4.23 mm)".
std::string DescribeNextPose(const extrinsic::NextPoseHint& hint);

// The intrinsics estimated from the target, with their 1-sigma and the views they came from.
std::string FormatIntrinsicsEstimate(IntrinsicsSource model,
                                     const TargetIntrinsicsResult& estimate);

}  // namespace ringcal::pipeline
