#include "camera/edge_correlation.h"

#include <algorithm>

namespace ringcal {

namespace {

// Sequences shorter than kMinSequence say nothing of their correlation; lags beyond kMaxLag
// (points along an edge) are not summed, and the sum stops before at the first lag that shows
// none.
constexpr size_t kMinSequence = 3;
constexpr size_t kMaxLag = 50;

}  // namespace

double CorrelatedNoiseInflation(const std::vector<std::vector<double>>& sequences) {
  std::vector<std::vector<double>> centred;
  double variance = 0;
  size_t longest = 0;
  for (const std::vector<double>& s : sequences) {
    if (s.size() < kMinSequence) continue;
    double mean = 0;
    for (double v : s) mean += v / static_cast<double>(s.size());
    std::vector<double> c;
    for (double v : s) c.push_back(v - mean), variance += (v - mean) * (v - mean);
    longest = std::max(longest, c.size());
    centred.push_back(std::move(c));
  }
  if (!(variance > 0)) return 1.0;
  double inflation = 1.0;
  for (size_t lag = 1; lag <= kMaxLag && lag < longest; ++lag) {
    double sum = 0;
    for (const std::vector<double>& c : centred)
      for (size_t i = 0; i + lag < c.size(); ++i) sum += c[i] * c[i + lag];
    const double rho = sum / variance;
    if (!(rho > 0)) break;
    inflation += 2 * rho;
  }
  return std::max(1.0, inflation);
}

double ContourResidualInflation(const std::vector<double>& residuals,
                                const std::vector<EdgeContour>& contours) {
  std::vector<std::vector<double>> sequences;
  size_t j = 0;
  for (const EdgeContour& contour : contours) {
    std::vector<double> signed_distance;
    for (const Eigen::Vector2d& u : *contour.points) {
      if (2 * j + 1 >= residuals.size()) return 1.0;
      const Eigen::Vector2d away = (u - contour.inside).normalized();
      signed_distance.push_back(residuals[2 * j] * away.x() + residuals[2 * j + 1] * away.y());
      ++j;
    }
    sequences.push_back(std::move(signed_distance));
  }
  if (2 * j != residuals.size()) return 1.0;
  return CorrelatedNoiseInflation(sequences);
}

}  // namespace ringcal
