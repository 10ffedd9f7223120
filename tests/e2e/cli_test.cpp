// The `ringcal` binary, run as a user would: exit codes, messages, files written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_run.h"
#include "common/version.h"
#include "io/dataset.h"
#include "io/exports.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::Ringcal;

// The line of `text` that starts with `start`; "" when none does.
std::string LineStartingWith(const std::string& text, const std::string& start) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(start, 0) == 0) return line;
  return "";
}

TEST(Cli, HelpAndVersion) {
  test::TempDir dir;
  const CliRun help = Ringcal("--help", dir);
  EXPECT_EQ(help.code, 0) << help.err;
  EXPECT_NE(help.out.find("evaluate"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("Exit status"), std::string::npos);
  const CliRun version = Ringcal("--version", dir);
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.out.find(kVersion), std::string::npos) << version.out;
}

TEST(Cli, UnknownOptionsAndCommandsExitTwoWithUsage) {
  test::TempDir dir;
  for (const char* args : {"--no-such-option", "frobnicate", "evaluate --bogus a b", ""}) {
    const CliRun r = Ringcal(args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

TEST(Cli, CheckNamesTheBadFile) {
  test::TempDir dir;
  const CliRun r = Ringcal("check " + (test::BadDir() / "manifests/missing_image").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nothere.png"), std::string::npos) << r.err;
}

TEST(Cli, CheckReadsTheBundledSample) {
  test::TempDir dir;
  const CliRun r = Ringcal("check " + (test::DataDir() / "../../resources/sample").string(), dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("8 poses, every file readable"), std::string::npos) << r.out;
}

TEST(Cli, CheckReportsEveryUnreadableScanOfADataset) {
  test::TempDir dir;
  fs::copy_file(test::BadDir() / "images/good_reference.png", dir / "a.png");
  fs::copy_file(test::BadDir() / "images/good_reference.png", dir / "b.png");
  fs::copy_file(test::BadDir() / "scans/binary_truncated.pcd", dir / "a.pcd");
  fs::copy_file(test::BadDir() / "scans/inf.pcd", dir / "b.pcd");
  const CliRun r = Ringcal("check " + dir.path().string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("a.pcd"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("b.pcd"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 problem(s)"), std::string::npos) << r.err;
}

// Regions of interest that miss their image or their scans: told before any calibration.
TEST(Cli, CheckTellsARegionThatMissesItsImageOrScans) {
  test::TempDir dir, ds;
  fs::copy(test::DataDir() / "../../resources/sample", ds.path(), fs::copy_options::recursive);
  auto d = ReadDatasetManifest(ds.path());
  ASSERT_TRUE(d.ok());
  d->poses[1].image_roi = ImageRoi{700, 10, 50, 50};
  d->poses[2].lidar_roi = LidarBox{{0, 50, 0}, {1, 51, 1}};
  d->poses[3].image_roi = ImageRoi{0, 0, 640, 480};              // the whole image: fine
  d->lidar.roi = LidarBox{{-100, -100, -100}, {100, 100, 100}};  // every point: fine
  ASSERT_TRUE(WriteDatasetManifest(*d, ds / "dataset.yaml").ok());
  const CliRun r = Ringcal("check " + ds.path().string(), dir);
  EXPECT_EQ(r.code, 2);
  // One line per region that misses, its kind inconsistent, naming the pose, its key and the
  // values at fault.
  const std::string p02 = LineStartingWith(r.err, "ringcal: error [inconsistent]: pose 'p02': ");
  EXPECT_NE(p02.find("image_roi"), std::string::npos) << r.err;
  EXPECT_NE(p02.find("(700, 10)"), std::string::npos) << r.err;
  EXPECT_NE(p02.find("640x480"), std::string::npos) << r.err;
  const std::string p03 = LineStartingWith(r.err, "ringcal: error [inconsistent]: pose 'p03': ");
  EXPECT_NE(p03.find("(lidar_roi)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 problem(s)"), std::string::npos) << r.err;
}

TEST(Cli, ExportWritesEveryFormatThatReadsBack) {
  test::TempDir dir;
  const CalibrationResult truth = test::SampleResult();
  ASSERT_TRUE(WriteResult(truth, dir / "result.json").ok());
  std::string args = "export " + (dir / "result.json").string();
  for (ExportFormat f : AllExportFormats())
    args += " --export " + ToString(f) + ":" + (dir / DefaultExportFileName(f)).string();
  const CliRun r = Ringcal(args, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (ExportFormat f : AllExportFormats()) {
    auto T = TransformFromExport(f, test::ReadText(dir / DefaultExportFileName(f)));
    ASSERT_TRUE(T.ok()) << ToString(f) << ": " << T.message();
    EXPECT_LT((T->Matrix() - truth.T_camera_lidar.Matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Cli, ExportOfABadResultExitsTwoAndLeavesExistingFilesAlone) {
  test::TempDir dir;
  test::WriteText(dir / "calib.txt", "precious");
  const CliRun r = Ringcal("export " + (test::BadDir() / "results/not_rotation.json").string() +
                               " --export kitti:" + (dir / "calib.txt").string(),
                           dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not_rotation.json"), std::string::npos) << r.err;
  EXPECT_EQ(test::ReadText(dir / "calib.txt"), "precious");
}

TEST(Cli, EvaluateMeasuresTranslationAndRotationError) {
  test::TempDir dir;
  CalibrationResult truth = test::SampleResult();
  CalibrationResult estimate = truth;
  // 3 mm along x and 0.1 deg about z, applied on the camera side.
  estimate.T_camera_lidar =
      Rigid3(Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * M_PI / 180, Eigen::Vector3d::UnitZ())),
             Eigen::Vector3d::Zero()) *
      truth.T_camera_lidar;
  estimate.T_camera_lidar =
      Rigid3(estimate.T_camera_lidar.rotation(),
             truth.T_camera_lidar.translation() + Eigen::Vector3d(0.003, 0, 0));
  ASSERT_TRUE(WriteResult(truth, dir / "truth.yaml").ok());
  ASSERT_TRUE(WriteResult(estimate, dir / "estimate.json").ok());
  const CliRun r = Ringcal(
      "evaluate " + (dir / "estimate.json").string() + " " + (dir / "truth.yaml").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("translation error: 3.000 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rotation error:    0.100 deg"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ringcal
