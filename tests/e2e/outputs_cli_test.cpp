// What the commands write, when the user's paths are wrong or hostile: outputs checked before
// the work, never an input, never a device or a folder, all of a run's files or none.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <set>

#include "cli_run.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

fs::path Sample() {
  return test::DataDir() / "../../resources/sample";
}

fs::path CopyOfSample(const test::TempDir& dir) {
  fs::copy(Sample(), dir / "ds", fs::copy_options::recursive);
  return dir / "ds";
}

std::set<std::string> Names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(OutputsCli, AnOutputThatCannotBeWrittenIsRefusedBeforeTheSolveAndNothingIsWritten) {
  test::TempDir dir;
  ASSERT_EQ(mkfifo((dir / "pipe.txt").c_str(), 0644), 0);
  for (const std::string& last : {"opencv:" + (dir / "missing" / "second.yaml").string(),
                                  "kitti:" + (dir / "pipe.txt").string()}) {
    const test::CliRun r =
        test::Ringcal("calibrate " + Sample().string() + " -o " + (dir / "res.json").string() +
                          " --export kitti:" + (dir / "first.txt").string() + " --export " + last,
                      dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.out.find("T_camera_lidar"), std::string::npos) << "solved first: " << r.out;
    EXPECT_FALSE(fs::exists(dir / "res.json"));
    EXPECT_FALSE(fs::exists(dir / "first.txt"));
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe.txt"));
}

TEST(OutputsCli, OverlayIntoAFolderPairedByNameIsRefusedAndNoImageChanges) {
  test::TempDir dir;
  const fs::path pair = dir / "pair";
  fs::create_directory(pair);
  for (const char* id : {"p01", "p02", "p03"}) {
    fs::copy_file(Sample() / id / "image.png", pair / (std::string(id) + ".png"));
    fs::copy_file(Sample() / id / "scan_000.pcd", pair / (std::string(id) + ".pcd"));
  }
  const std::string before = test::ReadText(pair / "p02.png");
  const test::CliRun r =
      test::Ringcal("overlay " + pair.string() + " " + (Sample() / "ground_truth.json").string() +
                        " -o " + pair.string(),
                    dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("[would_overwrite]"), std::string::npos) << r.err;
  EXPECT_EQ(test::ReadText(pair / "p02.png"), before);
  EXPECT_EQ(Names(pair).size(), 6u);
}

TEST(OutputsCli, OverlayLeavesItsFolderAsItWasWhenOnePictureCannotBeWritten) {
  test::TempDir dir;
  fs::create_directories(dir / "pictures" / "p05.png");  // a folder where a picture would go
  const test::CliRun r = test::Ringcal("overlay " + Sample().string() + " " +
                                           (Sample() / "ground_truth.json").string() + " -o " +
                                           (dir / "pictures").string(),
                                       dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("p05.png"), std::string::npos) << r.err;
  EXPECT_EQ(Names(dir / "pictures"), (std::set<std::string>{"p05.png"}));
}

TEST(OutputsCli, CheckDoesNotWriteItsManifestOverAFileOfTheDataset) {
  test::TempDir dir;
  const fs::path ds = CopyOfSample(dir);
  const std::string before = test::ReadText(ds / "p02" / "image.png");
  const test::CliRun r = test::Ringcal(
      "check " + ds.string() + " --write-manifest " + (ds / "p02" / "image.png").string(), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("[would_overwrite]"), std::string::npos) << r.err;
  EXPECT_EQ(test::ReadText(ds / "p02" / "image.png"), before);
}

TEST(OutputsCli, CalibrateDoesNotWriteItsResultOverTheDatasetsManifest) {
  test::TempDir dir;
  const fs::path ds = CopyOfSample(dir);
  const fs::path manifest = ds / "dataset.yaml";
  const std::string before = test::ReadText(manifest);
  const test::CliRun r =
      test::Ringcal("calibrate " + ds.string() + " -o " + manifest.string(), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("ringcal: error [would_overwrite]: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(manifest.string()), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("T_camera_lidar"), std::string::npos) << "solved first: " << r.out;
  EXPECT_EQ(test::ReadText(manifest), before);
}

TEST(OutputsCli, AScanThatCannotBeReadIsNamedWhileItsPoseGoesOn) {
  test::TempDir dir;
  const fs::path ds = CopyOfSample(dir);
  test::WriteText(ds / "p01" / "scan_002.pcd", "not a scan");
  const test::CliRun r =
      test::Ringcal("detect " + ds.string() + " -o " + (dir / "d.json").string(), dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("pose 'p01': a scan is left out"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scan_002.pcd"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ringcal
