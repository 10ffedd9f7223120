// `ringcal study`: the Monte Carlo tests of the paper's section V.A. Each trial draws 7 target
// poses on the paper's rig, simulates the lidar scans of each pose and the two ring contours with
// Gaussian noise of sigma_b pixels (1, 2 and 3 px), takes each circle's pose with intrinsics under
// the test's camera model (test 1: one focal length, the paper's unitary aspect ratio; test 2:
// two focal lengths), and solves the extrinsic transform by the robust refinement and, as the
// paper's reference, ICP.
//
// The intrinsics are, as in the paper, the true ones with Gaussian noise added (for test 1 with
// both focal lengths set to their mean), or, as ringcal does without a camera file, estimated from
// the noisy contours themselves under the model, the principal point held at its true value (the
// paper took it from Zhang's method).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "camera/intrinsics.h"
#include "common/progress.h"
#include "common/status.h"
#include "common/verdict.h"
#include "sim/simulation_options.h"

namespace ringcal::sim {

// "perturbed", "estimated", "joint": estimated, and besides each test's refinement a "joint" row,
// the intrinsics refined with the lidar's circles and the transform solved again with them
// (extrinsic/joint_refine.h, as `ringcal calibrate --camera-model joint` does).
enum class StudyIntrinsics { kPerturbed, kEstimated, kJoint };
std::string ToString(StudyIntrinsics intrinsics);

struct StudyOptions {
  std::vector<int> tests = {1, 2};  // 1: one-focal, 2: two-focal
  int trials = 50;                  // the paper's 50
  std::vector<double> noise_px = {1.0, 2.0, 3.0};
  uint64_t seed = 1;
  int contour_points = 360;  // per circle and view
  StudyIntrinsics intrinsics = StudyIntrinsics::kPerturbed;
  double focal_noise = 0.002;    // perturbed: relative 1-sigma of fx and fy
  double centre_noise_px = 1.0;  // perturbed: 1-sigma of cx and cy
  int threads = 0;               // 0 = one per core
  SimulationOptions rig = SimulationOptions::Paper();
  bool Check(std::string* why) const;
};

// One solve: a trial of one test at one noise level by one method; verdict: why not usable.
struct StudyRow : Verdict {
  int test = 0;
  double noise_px = 0;
  int trial = 0;
  std::string method;  // "refine", "icp" or "joint"
  double translation_mm = 0, rotation_deg = 0;
  double fx_error_percent = 0, fy_error_percent = 0;  // estimated against true intrinsics
  int poses_used = 0;
};

struct StudyResult {
  StudyOptions options;
  std::vector<StudyRow> rows;  // by test, noise, trial, method
  double seconds = 0;
};

// Fails on bad options or when the rig gives no poses; a trial that cannot be solved is a row
// with ok = false and the reason. Returns early (Status) when `cancel` is set. `progress` is called
// from whichever thread finished a trial.
StatusOr<StudyResult> RunStudy(const StudyOptions& options, const ProgressFn& progress = {},
                               const std::atomic<bool>* cancel = nullptr);

// The camera model of a test: "one-focal" (test 1) or "two-focal" (test 2).
std::string StudyCameraModel(int test);

}  // namespace ringcal::sim
