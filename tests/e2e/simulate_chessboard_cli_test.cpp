// `ringcal simulate --target chessboard` through the binary: the dataset it writes calibrates with
// `ringcal calibrate`, and its chessboard keys are checked as the manifest's are.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "io/dataset.h"
#include "io/result.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

TEST(SimulateChessboardCli, WritesAChessboardDatasetThatCalibrates) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  const test::CliRun sim =
      test::Ringcal("simulate " + ds.string() +
                        " --target chessboard --lidar vlp16 --poses 8 --scans 1 --seed 31",
                    dir);
  ASSERT_EQ(sim.code, 0) << sim.err;
  auto manifest = ReadDatasetManifest(ds);
  ASSERT_TRUE(manifest.ok()) << manifest.message();
  EXPECT_EQ(manifest->target.type, TargetType::kChessboard);
  EXPECT_EQ(manifest->target.chessboard.inner_corners[0], 5);
  EXPECT_DOUBLE_EQ(manifest->target.chessboard.square, 0.095);
  EXPECT_NE(test::ReadText(ds / "truth_poses.json").find("beams_on_board"), std::string::npos);

  const test::CliRun cal =
      test::Ringcal("calibrate " + ds.string() + " -o " + (dir / "r.json").string(), dir);
  ASSERT_EQ(cal.code, 0) << cal.err;
  auto result = ReadResult(dir / "r.json");
  auto truth = ReadResult(ds / "ground_truth.json");
  ASSERT_TRUE(result.ok() && truth.ok());
  int used = 0;
  for (const PoseOutcome& p : result->poses) used += p.used;
  EXPECT_GE(used, 7);
  EXPECT_LT(1000 * TranslationDistance(result->T_camera_lidar, truth->T_camera_lidar), 10.0);
  EXPECT_LT(RotationDistance(result->T_camera_lidar, truth->T_camera_lidar) * 180 / M_PI, 0.25);
}

TEST(SimulateChessboardCli, BadChessboardKeysExitTwoNamingTheKeyAndWriteNothing) {
  test::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {" --target chessboard --square 0", "target.square"},
      {" --target chessboard --inner-corners 1,7", "target.inner_corners"},
      {" --target chessboard --inner-corners 5", "--inner-corners"},
      {" --target chessboard --square 0.2", "board_width"},  // 6 squares of 0.2 m on 0.61 m
      {" --target chessboard --board-height 0.5", "board_height"},
      {" --target chessboard --fault occluded=1", "mismatched and second-board"},
      {" --square 0.1", "--target chessboard"},
  };
  for (const auto& [args, says] : cases) {
    const test::CliRun r = test::Ringcal("simulate " + (dir / "ds").string() + args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "ds")) << args;
  }
}

}  // namespace
}  // namespace ringcal
