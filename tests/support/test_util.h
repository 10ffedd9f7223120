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

}  // namespace ringcal::test
