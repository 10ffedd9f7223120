// The limits an input may claim, each refused one step past it with its kind, and taken at it.
#include <gtest/gtest.h>

#include <string>

#include "common/input_limits.h"
#include "common/status.h"
#include "io/dataset.h"
#include "pipeline/summary_json.h"
#include "sim/simulation_options.h"
#include "sim/study.h"
#include "test_util.h"

namespace ringcal {
namespace {

// A manifest of `poses` poses, all on the same two files (a pose's files may repeat; ids may not).
void WriteManifest(const std::filesystem::path& dir, int poses) {
  test::WriteText(dir / "image.png", "not read here");
  test::WriteText(dir / "scan.pcd", "not read here");
  std::string text = "format: ringcal-dataset/1\nposes:\n";
  for (int i = 0; i < poses; ++i)
    text += "  - {id: p" + std::to_string(i) + ", image: image.png, scans: [scan.pcd]}\n";
  test::WriteText(dir / "dataset.yaml", text);
}

TEST(InputLimits, AManifestOfMorePosesThanRingcalReadsIsTooLargeAndOneAtTheLimitIsRead) {
  test::TempDir dir;
  WriteManifest(dir.path(), kMaxPoses);
  auto at_limit = ReadDatasetManifest(dir / "dataset.yaml");
  ASSERT_TRUE(at_limit.ok()) << at_limit.message();
  EXPECT_EQ(at_limit->poses.size(), static_cast<size_t>(kMaxPoses));

  WriteManifest(dir.path(), kMaxPoses + 1);
  auto over = ReadDatasetManifest(dir / "dataset.yaml");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.code(), StatusCode::kTooLarge) << over.message();
  EXPECT_NE(over.message().find("dataset.yaml"), std::string::npos) << over.message();
  EXPECT_NE(over.message().find(std::to_string(kMaxPoses)), std::string::npos) << over.message();
}

TEST(InputLimits, AFolderPairingMorePosesThanRingcalReadsIsTooLarge) {
  test::TempDir dir;
  for (int i = 0; i <= kMaxPoses; ++i) {
    test::WriteText(dir / ("f" + std::to_string(i) + ".png"), "");
    test::WriteText(dir / ("f" + std::to_string(i) + ".pcd"), "");
  }
  auto over = OpenDataset(dir.path());
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.code(), StatusCode::kTooLarge) << over.message();
  EXPECT_NE(over.message().find(std::to_string(kMaxPoses + 1)), std::string::npos)
      << over.message();

  std::filesystem::remove(dir / "f0.png");  // the pcd left alone is a warning, not a pose
  auto at_limit = OpenDataset(dir.path());
  ASSERT_TRUE(at_limit.ok()) << at_limit.message();
  EXPECT_EQ(at_limit->poses.size(), static_cast<size_t>(kMaxPoses));
}

TEST(InputLimits, ASummarysRoundsMustBeAWholeNumberThatFitsACount) {
  extrinsic::CalibrateSummary s;
  s.rounds = 7;
  nlohmann::json tree = pipeline::SummaryToTree(s);
  std::string why;
  auto back = pipeline::SummaryFromTree(tree, &why);
  ASSERT_TRUE(back.has_value()) << why;
  EXPECT_EQ(back->rounds, 7);
  for (double bad : {1e300, -1.0, 2.5, 3e9}) {
    SCOPED_TRACE(bad);
    tree["rounds"] = bad;
    why.clear();
    EXPECT_FALSE(pipeline::SummaryFromTree(tree, &why).has_value());
    EXPECT_NE(why.find("rounds"), std::string::npos) << why;
  }
}

TEST(InputLimits, SimulatedContourNoiseAndContourPointsStopAtTheirLimits) {
  std::string why;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.contour_noise_px = sim::kMaxContourNoisePx;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.contour_noise_px = sim::kMaxContourNoisePx + 0.5;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("--pixel-noise"), std::string::npos) << why;

  sim::StudyOptions study;
  study.contour_points = 12000;
  EXPECT_TRUE(study.Check(&why)) << why;
  study.contour_points = 12001;
  EXPECT_FALSE(study.Check(&why));
  EXPECT_NE(why.find("12000"), std::string::npos) << why;
}

TEST(InputLimits, ASimulatedDatasetsPosesAndPlacedBoardsTogetherStayWithinADatasetsPoses) {
  std::string why;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = kMaxPoses - 2;
  o.placed_boards.assign(2, Rigid3());
  EXPECT_TRUE(o.Check(&why)) << why;
  o.placed_boards.push_back(Rigid3());
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find(std::to_string(kMaxPoses)), std::string::npos) << why;
}

}  // namespace
}  // namespace ringcal
