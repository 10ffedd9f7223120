// `ringcal simulate` through the binary, and its PCD files through PCL's own command-line tools.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "geometry/rigid3.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

TEST(SimulateCli, WritesADatasetWhosePcdFilesPclsToolsLoad) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  const test::CliRun r =
      test::Ringcal("simulate " + ds.string() + " --poses 3 --scans 2 --seed 9", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("simulated 3 poses x 2 scans"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(ds / "dataset.yaml"));
  EXPECT_TRUE(ReadResult(ds / "ground_truth.json").ok());

  const fs::path converter = "/usr/bin/pcl_pcd2ply";
  ASSERT_TRUE(fs::exists(converter)) << "pcl-tools is not installed (packaging/install-deps.sh)";
  const std::string cmd = converter.string() + " " + (ds / "p01/scan_000.pcd").string() + " " +
                          (dir / "scan.ply").string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto pcd = ReadScan(ds / "p01/scan_000.pcd");
  auto ply = ReadScan(dir / "scan.ply");
  ASSERT_TRUE(pcd.ok() && ply.ok()) << ply.message();
  ASSERT_EQ(ply->points.size(), pcd->points.size());
  EXPECT_EQ(ply->points[10].x, pcd->points[10].x);
  EXPECT_EQ(ply->points[10].layer, pcd->points[10].layer);
}

TEST(SimulateCli, PaperPresetAndGroundTruthElsewhere) {
  test::TempDir dir;
  const test::CliRun r =
      test::Ringcal("simulate " + (dir / "ds").string() +
                        " --preset paper --scans 1 --ground-truth " + (dir / "truth.yaml").string(),
                    dir);
  ASSERT_EQ(r.code, 0) << r.err;
  auto gt = ReadResult(dir / "truth.yaml");
  ASSERT_TRUE(gt.ok()) << gt.message();
  EXPECT_EQ(gt->poses.size(), 7u);
  EXPECT_LT((gt->T_camera_lidar.translation() - Eigen::Vector3d(-0.2, 0.8, 1.8)).norm(), 1e-12);
}

// A second target in two poses: the ground truth marks them unused, and `calibrate` solves from
// the rest, telling why each of them was left out.
TEST(SimulateCli, ASecondTargetFaultIsSeenAndLeftOut) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  ASSERT_EQ(
      test::Ringcal("simulate " + ds.string() + " --scans 2 --seed 5 --fault second-target=2", dir)
          .code,
      0);
  auto gt = ReadResult(ds / "ground_truth.json");
  ASSERT_TRUE(gt.ok());
  int unused = 0;
  for (const PoseOutcome& p : gt->poses)
    if (!p.used) {
      ++unused;
      EXPECT_NE(p.reason.find("second target"), std::string::npos) << p.reason;
    }
  EXPECT_EQ(unused, 2);
  // Six poses of two scans leave the transform some 16 mm uncertain, which the precision gate
  // refuses by default; what is under test is why each pose was left out.
  const test::CliRun c = test::Ringcal(
      "calibrate " + ds.string() + " --max-sigma 0 -o " + (dir / "r.json").string(), dir);
  ASSERT_EQ(c.code, 0) << c.err;
  auto r = ReadResult(dir / "r.json");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->poses.size(), gt->poses.size());
  for (size_t i = 0; i < r->poses.size(); ++i) {
    if (gt->poses[i].used) continue;  // a clean pose may still be turned down as an outlier
    EXPECT_FALSE(r->poses[i].used) << r->poses[i].id;
    EXPECT_TRUE(r->poses[i].reason.find("2 rings in view") != std::string::npos ||
                r->poses[i].reason.find("2 boards with a hole") != std::string::npos)
        << r->poses[i].reason;
  }
}

TEST(SimulateCli, BadOptionsExitTwoAndWriteNothing) {
  test::TempDir dir;
  for (const char* args : {" --poses 0", " --fault mismatched=9", " --fault smoke",
                           " --distortion 0.1,x", " --preset moon"}) {
    const test::CliRun r = test::Ringcal("simulate " + (dir / "ds").string() + args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(dir / "ds")) << args;
  }
}

// A 16-layer 360 deg lidar mounted 1.7 m over the ground, written without its ring field: the
// dataset calibrates end to end, and an unknown model or an option that does not fit it is bad
// input.
TEST(SimulateCli, AVlp16DatasetWithoutRingFieldCalibrates) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  const test::CliRun sim = test::Ringcal("simulate " + ds.string() +
                                             " --lidar vlp16 --scans 2 --seed 4 --mount-height "
                                             "1.7 --no-ring-field",
                                         dir);
  ASSERT_EQ(sim.code, 0) << sim.err;
  auto scan = ReadScan(ds / "p01/scan_000.pcd");
  ASSERT_TRUE(scan.ok()) << scan.message();
  EXPECT_FALSE(scan->has_layer);
  EXPECT_GT(scan->points.size(), 16000u);  // a whole sweep, not the paper's sector
  const test::CliRun cal =
      test::Ringcal("calibrate " + ds.string() + " -o " + (dir / "r.json").string(), dir);
  ASSERT_EQ(cal.code, 0) << cal.err;
  auto result = ReadResult(dir / "r.json");
  auto truth = ReadResult(ds / "ground_truth.json");
  ASSERT_TRUE(result.ok() && truth.ok());
  EXPECT_LT(1000 * TranslationDistance(result->T_camera_lidar, truth->T_camera_lidar), 20.0);

  EXPECT_EQ(test::Ringcal("simulate " + (dir / "x").string() + " --lidar hdl64", dir).code, 2);
  EXPECT_EQ(
      test::Ringcal("simulate " + (dir / "y").string() + " --lidar os1-64 --layers 8", dir).code,
      2);
  EXPECT_EQ(
      test::Ringcal("simulate " + (dir / "z").string() + " --lidar vlp16 --scan-time 0.5", dir)
          .code,
      2);
}

}  // namespace
}  // namespace ringcal
