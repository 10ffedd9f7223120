// Small statistics shared by the benchmarks.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace ringcal::bench {

// The q-quantile (0..1) of values, nearest rank; NaN for none.
inline double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5))];
}

// The mean of values; NaN for none.
inline double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? NAN : sum / static_cast<double>(v.size());
}

// Per axis k, the spread of errors over the trials (RMS) over the mean reported 1-sigma: 1 when
// the 1-sigma says what the trials show.
template <typename Vector>
double SpreadOverSigma(const std::vector<Vector>& errors, const std::vector<Vector>& sigmas,
                       int k) {
  double spread = 0, sigma = 0;
  for (size_t i = 0; i < errors.size(); ++i)
    spread += errors[i](k) * errors[i](k), sigma += sigmas[i](k);
  return std::sqrt(spread / errors.size()) / (sigma / errors.size());
}

}  // namespace ringcal::bench
