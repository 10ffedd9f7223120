// `ringcal simulate`: a whole synthetic dataset with its ground truth.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "common/progress.h"
#include "common/status.h"
#include "sim/simulation_options.h"

namespace ringcal::sim {

inline constexpr const char* kTruthPosesFormat = "ringcal-sim-truth/1";
inline constexpr const char* kContoursFormat = "ringcal-contours/1";

struct SimulationSummary {
  int poses = 0;
  int scans = 0;
  double seconds = 0;
  std::filesystem::path dataset;       // the folder holding dataset.yaml
  std::filesystem::path ground_truth;  // ringcal-result/1 file with the true transform
  std::filesystem::path truth_poses;   // per-pose true centres and normals in both frames
};

// Writes the dataset into `out_dir` (which must not exist or be empty): dataset.yaml,
// camera.yaml, pNN/image.png, pNN/scan_KKK.pcd, truth_poses.json and, with contour noise,
// contours.json. The ground truth goes to `ground_truth` (default out_dir/ground_truth.json).
// The folder appears whole or not at all: it is built under a temporary name and renamed.
// The same options give the same bytes.
StatusOr<SimulationSummary> SimulateDataset(const SimulationOptions& options,
                                            const std::filesystem::path& out_dir,
                                            const std::filesystem::path& ground_truth = {},
                                            const ProgressFn& progress = {});

}  // namespace ringcal::sim
