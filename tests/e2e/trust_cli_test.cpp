// `ringcal calibrate` refuses, exit 3 and nothing written, when its answer cannot be trusted:
// poses that disagree beyond their detections' uncertainty, a 1-sigma above --max-sigma.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli_run.h"
#include "io/result.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

// The simulated set of the issue: ten poses, one pair of them exchanging images. Rejecting all
// good poses but `good` leaves those and the two mismatched.
struct MismatchedSet {
  test::TempDir dir;
  fs::path ds = dir / "ds";
  std::vector<std::string> good, bad;
  MismatchedSet() {
    EXPECT_EQ(
        test::Ringcal(
            "simulate " + ds.string() + " --seed 5 --poses 10 --scans 3 --fault mismatched=1", dir)
            .code,
        0);
    auto truth = ReadResult(ds / "ground_truth.json");
    EXPECT_TRUE(truth.ok()) << truth.message();
    for (const PoseOutcome& p : truth->poses) (p.used ? good : bad).push_back(p.id);
  }
  std::string RejectAllGoodBut(size_t keep) const {
    std::string ids;
    for (size_t i = keep; i < good.size(); ++i) ids += (ids.empty() ? "" : ",") + good[i];
    return ids;
  }
};

TEST(TrustCli, TwoGoodAndTwoMismatchedPosesAreRefusedAndNothingIsWritten) {
  const MismatchedSet set;
  ASSERT_EQ(set.bad.size(), 2u);
  const fs::path result = set.dir / "r.json", kitti = set.dir / "calib.txt";
  const test::CliRun c =
      test::Ringcal("calibrate " + set.ds.string() + " --reject " + set.RejectAllGoodBut(2) +
                        " -o " + result.string() + " --export kitti:" + kitti.string(),
                    set.dir);
  EXPECT_EQ(c.code, 3) << c.out << c.err;
  EXPECT_NE(c.err.find("calibration refused [disagrees]: "), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("no consistent set of 3"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(result));
  EXPECT_FALSE(fs::exists(kitti));
}

// Three good poses and the two mismatched: the consistent three are solved, the others set
// aside; the result is presented when the limit allows its 1-sigma, refused when not.
TEST(TrustCli, AConsistentMajorityIsUsedAndTheLimitDecidesWhetherItIsPresented) {
  const MismatchedSet set;
  const fs::path result = set.dir / "r.json";
  const std::string base = "calibrate " + set.ds.string() + " --reject " + set.RejectAllGoodBut(3) +
                           " -o " + result.string();
  const test::CliRun open = test::Ringcal(base + " --max-sigma 0", set.dir);
  ASSERT_EQ(open.code, 0) << open.err;
  auto r = ReadResult(result);
  ASSERT_TRUE(r.ok() && r->covariance) << r.message();
  for (const PoseOutcome& p : r->poses) {
    const bool good =
        std::find(set.good.begin(), set.good.begin() + 3, p.id) != set.good.begin() + 3;
    EXPECT_EQ(p.used, good) << p.id << ": " << p.reason;
  }
  const double sigma_mm = 1000 * std::sqrt(r->covariance->bottomRightCorner<3, 3>().trace());
  fs::remove(result);
  const test::CliRun strict =
      test::Ringcal(base + " --max-sigma " + std::to_string(0.9 * sigma_mm), set.dir);
  EXPECT_EQ(strict.code, 3) << strict.out;
  EXPECT_NE(strict.err.find("calibration refused [too_uncertain]: "), std::string::npos)
      << strict.err;
  // It says which pose would help most.
  EXPECT_NE(strict.err.find("the pose that would help most: a board at"), std::string::npos)
      << strict.err;
  EXPECT_FALSE(fs::exists(result));
  const test::CliRun loose =
      test::Ringcal(base + " --max-sigma " + std::to_string(1.1 * sigma_mm), set.dir);
  EXPECT_EQ(loose.code, 0) << loose.err;
  EXPECT_TRUE(fs::exists(result));
}

TEST(TrustCli, ANegativeLimitIsBadInput) {
  const MismatchedSet set;
  const test::CliRun c = test::Ringcal(
      "calibrate " + set.ds.string() + " --max-sigma -1 -o " + (set.dir / "r.json").string(),
      set.dir);
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("--max-sigma"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace ringcal
