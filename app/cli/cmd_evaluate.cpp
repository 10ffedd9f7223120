// `ringcal evaluate RESULT GROUND_TRUTH`: how far a calibration result is from the truth.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/cli_app.h"
#include "geometry/rotation.h"
#include "io/result.h"

namespace ringcal::cli {

namespace {

struct EvaluateOptions {
  std::string result;
  std::string truth;
};

int RunEvaluate(const EvaluateOptions& o) {
  auto result = ReadResult(o.result);
  if (!result) return BadInput(result);
  auto truth = ReadResult(o.truth);
  if (!truth) return BadInput(truth);

  const Rigid3& T = result->T_camera_lidar;
  const Rigid3& G = truth->T_camera_lidar;
  const Eigen::Vector3d dt = (T.translation() - G.translation()) * 1000.0;
  // Rotation error as the rotation vector of R_true^T R_estimated (right perturbation).
  const Eigen::Vector3d dw =
      RotationVectorFromMatrix(G.RotationMatrix().transpose() * T.RotationMatrix()) * 180.0 / M_PI;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "translation error: " << dt.norm() << " mm  (x " << dt.x() << ", y " << dt.y()
            << ", z " << dt.z() << ")\n";
  std::cout << "rotation error:    " << RotationDistance(T, G) * 180.0 / M_PI << " deg (x "
            << dw.x() << ", y " << dw.y() << ", z " << dw.z() << ")\n";
  if (result->intrinsics && truth->intrinsics) {
    const Intrinsics& k = *result->intrinsics;
    const Intrinsics& g = *truth->intrinsics;
    auto rel = [](double a, double b) { return 100.0 * (a - b) / b; };
    std::cout << "intrinsics error:  fx " << rel(k.fx, g.fx) << " %, fy " << rel(k.fy, g.fy)
              << " %, principal point " << std::hypot(k.cx - g.cx, k.cy - g.cy) << " px\n";
  }
  return kExitOk;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Compare a result with a ground truth: translation (mm) and rotation (deg) error");
  cmd->add_option("RESULT", o->result, "Result file (.json or .yaml)")->required();
  cmd->add_option("GROUND_TRUTH", o->truth, "Ground-truth result file")->required();
  cmd->callback([o, exit_code] { *exit_code = RunEvaluate(*o); });
}

}  // namespace ringcal::cli
