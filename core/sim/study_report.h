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

// How a quantity spreads over the solved trials (0 for none).
struct Spread {
  double median = 0, mean = 0, p10 = 0, p25 = 0, p75 = 0, p90 = 0;
};
Spread SpreadOf(std::vector<double> values);

// The solves of one test at one noise level by one method.
struct StudyCell {
  int test = 0;
  double noise_px = 0;
  std::string method;
  int solved = 0, failed = 0;
  Spread translation_mm, rotation_deg;                              // over the solved trials
  double fx_error_percent_median = 0, fy_error_percent_median = 0;  // signed
};

// By test, noise level and method, in the rows' order.
std::vector<StudyCell> SummariseStudy(const StudyResult& result);

// A fixed-width table of the cells, for the terminal.
std::string FormatStudyTable(const std::vector<StudyCell>& cells);

// study.csv, summary.json and study.png into `dir`. The folder appears whole or not at all.
Status WriteStudy(const StudyResult& result, const std::filesystem::path& dir);

// The figure alone (used by WriteStudy): BGR, a row of two panels per test.
Status WriteStudyPlot(const StudyResult& result, const std::vector<StudyCell>& cells,
                      const std::filesystem::path& png);

}  // namespace ringcal::sim
