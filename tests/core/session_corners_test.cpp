// A chessboard dataset's camera file tested on the poses' own corners by the session
// (pipeline/session_corners.cpp): kept when it is the camera's, refitted when the corners reject
// it, the refit's uncertainty in the result's 1-sigma, `--camera-model given` keeping the file.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/rotation.h"
#include "io/intrinsics_io.h"
#include "pipeline/session.h"
#include "sim/lidar_presets.h"
#include "sim/simulator.h"
#include "test_util.h"

namespace ringcal {
namespace {

struct Solved {
  bool refit_tested = false, refitted = false;
  std::string why;  // the test's, when it could not be made
  double t_mm = NAN;
  std::optional<CalibrationResult> result;
  extrinsic::CalibrateSummary::Outcome outcome = extrinsic::CalibrateSummary::Outcome::kNotPossible;
};

// A simulated VLP-16 + pinhole chessboard set (10 poses, seed 103: not the benchmark's seeds),
// made once a test.
struct Simulated {
  test::TempDir dir;
  Intrinsics camera;  // the true intrinsics
  Rigid3 T_camera_lidar;
};
const Simulated& Dataset() {
  static Simulated s;  // removed with its folder at exit
  static const bool made = [] {
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    o.lidar = *sim::LidarPreset("vlp16");
    o.UseChessboard(sim::SimulationOptions::RecordedChessboard());
    o.seed = 103;
    o.poses = 10;
    o.scans_per_pose = 1;
    auto written = sim::SimulateDataset(o, s.dir / "ds", {}, {});
    EXPECT_TRUE(written.ok()) << written.message();
    s.camera = o.camera;
    s.T_camera_lidar = o.T_camera_lidar;
    return written.ok();
  }();
  EXPECT_TRUE(made);
  return s;
}

// That set with its camera file moved fx, fy by fx_percent and cy by cy_px, calibrated with
// `model`.
Solved SimulateAndSolve(double fx_percent, double cy_px,
                        std::optional<IntrinsicsSource> model = std::nullopt,
                        double max_sigma = 0) {
  const Simulated& d = Dataset();
  Solved out;
  Intrinsics k = d.camera;
  k.fx *= 1 + fx_percent / 100;
  k.fy *= 1 + fx_percent / 100;
  k.cy += cy_px;
  EXPECT_TRUE(WriteIntrinsicsOpenCv(k, d.dir / "ds" / "camera.yaml").ok());
  pipeline::SessionOptions options;
  options.camera_model = model;
  // A 640 x 480 camera refitted on 10 views is uncertain (the trust gate refuses it at its
  // default 10 mm); the tests look at the result itself unless they ask for the gate.
  options.solver.max_translation_sigma = max_sigma;
  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(d.dir / "ds" / "dataset.yaml", {}, options, &warnings);
  EXPECT_TRUE(session.ok()) << session.message();
  if (!session) return out;
  const auto solved = session->Solve();
  out.outcome = solved.summary.outcome;
  out.refit_tested = session->corner_refit() && session->corner_refit()->usable;
  out.refitted = session->CornersRefitUsed();
  if (session->corner_refit()) out.why = session->corner_refit()->verdict;
  if (!solved.result) return out;
  out.result = solved.result;
  out.t_mm = 1000 * TranslationDistance(solved.result->T_camera_lidar, d.T_camera_lidar);
  return out;
}

TEST(SessionCorners, TheCamerasOwnFileIsKept) {
  const Solved s = SimulateAndSolve(0, 0, std::nullopt, 0.010);  // through the trust gate
  EXPECT_TRUE(s.refit_tested) << s.why;
  EXPECT_FALSE(s.refitted);
  ASSERT_TRUE(s.result);
  EXPECT_EQ(s.result->camera_model, IntrinsicsSource::kGiven);
  EXPECT_FALSE(s.result->intrinsics_sigma);
}

TEST(SessionCorners, AFileTheCornersRejectIsRefittedAndItsUncertaintyReported) {
  // 1 % and 15 px: a file from another day. The refit's transform lies closer to the truth than
  // the file's, which `--camera-model given` keeps.
  const Solved refit = SimulateAndSolve(1.0, 15);
  const Solved kept = SimulateAndSolve(1.0, 15, IntrinsicsSource::kGiven);
  ASSERT_TRUE(refit.result);
  ASSERT_TRUE(kept.result);
  EXPECT_TRUE(refit.refitted);
  EXPECT_FALSE(kept.refit_tested);
  EXPECT_EQ(refit.result->camera_model, IntrinsicsSource::kCorners);
  EXPECT_EQ(kept.result->camera_model, IntrinsicsSource::kGiven);
  ASSERT_TRUE(refit.result->intrinsics_sigma);
  ASSERT_TRUE(refit.result->intrinsics);
  const Eigen::Vector4d& sg = *refit.result->intrinsics_sigma;
  const Intrinsics truth = sim::SimulationOptions::Default().camera;
  EXPECT_LT(std::abs(refit.result->intrinsics->cy - truth.cy), 4 * sg(3));
  EXPECT_LT(std::abs(refit.result->intrinsics->fx - truth.fx), 4 * sg(0));
  EXPECT_GT(sg(0), 0.05);  // px: a refit of 10 views is not exact
  EXPECT_LT(sg(0), 20.0);
  EXPECT_LT(refit.t_mm, kept.t_mm);
  // The refit's share widens the 1-sigma over what the same poses give with the true file.
  const Solved exact = SimulateAndSolve(0, 0);
  ASSERT_TRUE(exact.result);
  ASSERT_TRUE(refit.result->covariance && exact.result->covariance);
  const double refit_var = refit.result->covariance->bottomRightCorner<3, 3>().trace();
  const double exact_var = exact.result->covariance->bottomRightCorner<3, 3>().trace();
  EXPECT_GT(refit_var, 1.2 * exact_var);
  // And the refit's error lies within its 1-sigma's reach (3 sigma over x, y and z).
  EXPECT_LT(refit.t_mm, 3 * 1000 * std::sqrt(refit_var));
}

TEST(SessionCorners, ARefitTooUncertainToTrustIsRefused) {
  // The same file through the default trust gate (10 mm): the refit's share is most of the
  // 1-sigma, and the result is refused, not presented.
  const Solved s = SimulateAndSolve(1.0, 15, std::nullopt, 0.010);
  EXPECT_FALSE(s.result);
  EXPECT_EQ(s.outcome, extrinsic::CalibrateSummary::Outcome::kTooUncertain);
}

}  // namespace
}  // namespace ringcal
