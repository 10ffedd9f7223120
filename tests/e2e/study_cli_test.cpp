// `ringcal study` through the binary: what it writes and prints, and its refusals (exit 2).
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

TEST(StudyCli, OneTrialOfTestTwoWritesItsFiles) {
  test::TempDir dir;
  const auto out = dir / "study";
  const test::CliRun r = test::Ringcal("study --test 2 --trials 1 -o " + out.string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 two-focal"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("one-focal"), std::string::npos) << r.out;
  for (const char* f : {"study.csv", "summary.json", "study.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST(StudyCli, BadOptionsAndAFolderInUseExitTwo) {
  test::TempDir dir;
  const fs::path used = dir / "used";
  fs::create_directories(used);
  test::WriteText(used / "notes.txt", "mine");
  test::CliRun r = test::Ringcal("study --trials 1 -o " + used.string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("[would_overwrite]"), std::string::npos) << r.err;
  EXPECT_EQ(test::ReadText(used / "notes.txt"), "mine");
  r = test::Ringcal("study --trials 0 -o " + (dir / "a").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--trials"), std::string::npos) << r.err;
  r = test::Ringcal("study --test 3 -o " + (dir / "b").string(), dir);
  EXPECT_EQ(r.code, 2);
  r = test::Ringcal("study --trials 1 --focal-noise -1 -o " + (dir / "c").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(dir / "a") || fs::exists(dir / "b") || fs::exists(dir / "c"));
}

}  // namespace
}  // namespace ringcal
