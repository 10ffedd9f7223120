// How long work says how far it is: the stage in words ("detecting pose 3/8") and the fraction
// done, 0 to 1. Detection, the solve, the simulator and the study all take one; the CLI draws it
// as a line, the workbench as its progress bar.
#pragma once

#include <functional>
#include <string>

namespace ringcal {

using ProgressFn = std::function<void(const std::string& stage, double fraction)>;

}  // namespace ringcal
