// Helpers shared by the core tests: a scratch folder per test and the test data folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/result.h"

namespace ringcal::test {

// A fresh folder under the system temp dir, removed with everything in it at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void WriteText(const std::filesystem::path& path, const std::string& text);
std::string ReadText(const std::filesystem::path& path);

// tests/data, and tests/data/bad.
std::filesystem::path DataDir();
std::filesystem::path BadDir();

// The q-quantile (0..1) of values, nearest rank.
double Percentile(std::vector<double> values, double q);

// A result with a non-trivial transform, intrinsics, covariance and poses.
CalibrationResult SampleResult();

// A ROS camera_info YAML (what camera_calibration writes as ost.yaml): fx 700.5, fy 690.75,
// cx 320.25, cy 240.5, plumb_bob distortion [-0.2, 0.05, 0.001, 0.002, 0], 640 x 480.
extern const char* const kRosCameraInfo;

}  // namespace ringcal::test
