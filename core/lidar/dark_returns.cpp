#include "lidar/dark_returns.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace ringcal::lidar {

std::vector<size_t> BrightReturns(const std::vector<float>& intensities) {
  std::vector<size_t> all(intensities.size());
  std::iota(all.begin(), all.end(), 0);
  if (intensities.empty()) return all;
  if (std::any_of(intensities.begin(), intensities.end(),
                  [](float v) { return !std::isfinite(v); }))
    return all;
  const auto [lo, hi] = std::minmax_element(intensities.begin(), intensities.end());
  if (!(*hi > *lo) || *lo < 0) return all;  // one level, or not an amount of light
  // Otsu works on 8-bit values: the intensities' logarithms spread over 0..255. Light falls off
  // as ratios (with range, with the angle of incidence), and on a linear scale the white class,
  // spread over far more levels than the black, would be split within itself.
  const double from = std::log1p(*lo), to = std::log1p(*hi);
  cv::Mat levels(1, static_cast<int>(intensities.size()), CV_8U);
  for (size_t i = 0; i < intensities.size(); ++i)
    levels.at<uint8_t>(0, static_cast<int>(i)) = static_cast<uint8_t>(
        std::lround(255.0 * (std::log1p(intensities[i]) - from) / (to - from)));
  cv::Mat classes;
  const double threshold =
      cv::threshold(levels, classes, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<size_t> bright;
  double dark_sum = 0, bright_sum = 0;
  for (size_t i = 0; i < intensities.size(); ++i) {
    if (levels.at<uint8_t>(0, static_cast<int>(i)) > threshold) {
      bright.push_back(i);
      bright_sum += intensities[i];
    } else {
      dark_sum += intensities[i];
    }
  }
  const double n = static_cast<double>(intensities.size());
  const double dark = n - static_cast<double>(bright.size());
  if (dark < kMinDarkShare * n || dark > kMaxDarkShare * n || bright.empty()) return all;
  const double dark_mean = dark_sum / dark, bright_mean = bright_sum / (n - dark);
  if (bright_mean < kMinBrightToDark * dark_mean) return all;
  return bright;
}

}  // namespace ringcal::lidar
