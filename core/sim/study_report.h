// What `ringcal study` writes: a row per solve (study.csv), the statistics per test, noise level
// and method (summary.json and the table on the terminal), and the paper's figures 5 and 6 as one
// picture (study.png: translation and rotation error against the image noise, a row per test).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/status.h"
#include "sim/study.h"

namespace ringcal::sim {

inline constexpr const char* kStudyFormat = "ringcal-study/1";

// The solves of one test at one noise level by one method.
struct StudyCell {
  int test = 0;
  double noise_px = 0;
  std::string method;
  int solved = 0, failed = 0;
  // Over the solved trials.
  double translation_mm_median = 0, translation_mm_mean = 0, translation_mm_p10 = 0,
         translation_mm_p25 = 0, translation_mm_p75 = 0, translation_mm_p90 = 0;
  double rotation_deg_median = 0, rotation_deg_mean = 0, rotation_deg_p10 = 0, rotation_deg_p25 = 0,
         rotation_deg_p75 = 0, rotation_deg_p90 = 0;
  double fx_error_percent_median = 0, fy_error_percent_median = 0;  // signed
};

// By test, noise level and method, in the rows' order.
std::vector<StudyCell> SummariseStudy(const StudyResult& result);

// A fixed-width table of the cells, for the terminal.
std::string FormatStudyTable(const std::vector<StudyCell>& cells);

// Whether `dir` can receive the study: it must not exist, or be an empty folder, and its parent
// must exist. The message names the folder.
Status CheckStudyFolder(const std::filesystem::path& dir);

// study.csv, summary.json and study.png into `dir`. The folder appears whole or not at all.
Status WriteStudy(const StudyResult& result, const std::filesystem::path& dir);

// The figure alone (used by WriteStudy): BGR, a row of two panels per test.
Status WriteStudyPlot(const StudyResult& result, const std::vector<StudyCell>& cells,
                      const std::filesystem::path& png);

}  // namespace ringcal::sim
