// The tests of the options structs' Check(std::string* why): a refused value names its field, the
// value and what it should be ("min_poses is 0: it should be at least 2"). Each returns whether
// the value passes, and sets *why (when given) when it does not; a NaN passes none.
#pragma once

#include <string>

namespace ringcal {

// m: the range of a fit's or a test's distance tolerance (the lidar's radius misfit and border
// RMS, the solver's outlier floor). Below a millimetre no lidar measures; above a metre the
// tolerance tests nothing on a board of that size.
constexpr double kMinToleranceM = 0.001;
constexpr double kMaxToleranceM = 1.0;

bool OptionIn(std::string* why, const std::string& field, double value, double lo, double hi);
bool OptionAtLeast(std::string* why, const std::string& field, double value, double lo);
bool OptionAbove(std::string* why, const std::string& field, double value, double lo);

}  // namespace ringcal
