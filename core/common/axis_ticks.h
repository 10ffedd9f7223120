// The step between a chart's axis ticks: a round number (1, 2 or 5 times a power of ten), the
// smallest that gives at most `ticks` steps up to `top`. The study's figure and the workbench's
// residual chart draw their axes with it.
#pragma once

#include <algorithm>
#include <cmath>

namespace ringcal {

inline double AxisTickStep(double top, int ticks) {
  constexpr double kSmallestTop = 1e-9;  // an empty axis still gets a finite step
  const double raw = std::max(top, kSmallestTop) / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

}  // namespace ringcal
