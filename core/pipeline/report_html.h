// The calibration report: one self-contained HTML page to archive with a rig's calibration or to
// send to a colleague. The summary (transform, 1-sigma, pose table), the intrinsics used, a chart
// of the poses' residuals, and every pose's overlay (lidar impacts over its image) with its
// verdicts; the pictures are embedded, so the page needs nothing beside it.
#pragma once

#include <string>

#include "domain/result.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

// `summary`: the text the CLI prints and the workbench shows (FormatSummary), shown as it is, with
// the intrinsics estimate when the session estimated them. Reads each pose's image and scans
// again for its overlay; a pose whose image cannot be read shows why instead.
std::string CalibrationReportHtml(const Session& session, const CalibrationResult& result,
                                  const std::string& summary, const ProgressFn& progress = {});

}  // namespace ringcal::pipeline
