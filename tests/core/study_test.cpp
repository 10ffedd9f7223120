// The paper's Monte Carlo study (sim/study.h): the rows it solves, its determinism over threads,
// the one-focal model's bias on the fx != fy camera, and what it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "common/status.h"
#include "io/image_io.h"
#include "sim/study.h"
#include "sim/study_report.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

sim::StudyOptions Small(int trials) {
  sim::StudyOptions o;
  o.trials = trials;
  o.noise_px = {1.0};
  o.rig.scans_per_pose = 4;
  return o;
}

double MedianOf(const std::vector<sim::StudyRow>& rows, int test, double sim::StudyRow::*field) {
  std::vector<double> v;
  for (const auto& r : rows)
    if (r.usable && r.test == test && r.method == "refine") v.push_back(std::abs(r.*field));
  return test::Percentile(v, 0.5);
}

TEST(Study, SolvesEveryTrialAndGivesTheSameRowsOnAnyNumberOfThreads) {
  sim::StudyOptions o = Small(3);
  o.noise_px = {1.0, 3.0};
  o.threads = 1;
  auto one = sim::RunStudy(o);
  o.threads = 2;
  auto two = sim::RunStudy(o);
  ASSERT_TRUE(one.ok() && two.ok()) << one.message() << two.message();
  ASSERT_EQ(one->rows.size(), 2u * 2u * 3u * 2u);  // tests x noise x trials x methods
  for (size_t i = 0; i < one->rows.size(); ++i) {
    const sim::StudyRow& a = one->rows[i];
    EXPECT_TRUE(a.usable) << a.verdict;
    EXPECT_EQ(a.test, two->rows[i].test);
    EXPECT_EQ(a.method, two->rows[i].method);
    EXPECT_EQ(a.translation_mm, two->rows[i].translation_mm);
    EXPECT_GE(a.poses_used, 3);
    EXPECT_TRUE(std::isfinite(a.translation_mm) && a.translation_mm > 0);
    EXPECT_LT(a.translation_mm, 500.0);
  }
  EXPECT_EQ(one->rows.front().test, 1);
  EXPECT_EQ(one->rows.back().test, 2);
}

TEST(Study, TheOneFocalModelIsBiasedOnACameraWithTwoFocalLengths) {
  // The paper's finding: fx = 820, fy = 805 forced equal costs translation accuracy.
  const auto r = sim::RunStudy(Small(6));
  ASSERT_TRUE(r.ok()) << r.message();
  const double f1 = MedianOf(r->rows, 1, &sim::StudyRow::fx_error_percent);
  const double f2 = MedianOf(r->rows, 2, &sim::StudyRow::fx_error_percent);
  EXPECT_GT(f1, 0.6);  // (820 + 805) / 2 is 0.9 % off either focal length
  EXPECT_LT(f2, 0.4);  // the 0.2 % perturbation only
  EXPECT_LT(MedianOf(r->rows, 2, &sim::StudyRow::translation_mm),
            MedianOf(r->rows, 1, &sim::StudyRow::translation_mm));
}

TEST(Study, EstimatedIntrinsicsComeFromTheContours) {
  sim::StudyOptions o = Small(1);
  o.tests = {2};
  o.noise_px = {0.3};
  o.intrinsics = sim::StudyIntrinsics::kEstimated;
  const auto r = sim::RunStudy(o);
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->rows.size(), 2u);
  EXPECT_TRUE(r->rows[0].usable) << r->rows[0].verdict;
  EXPECT_NE(r->rows[0].fx_error_percent, 0.0);
  EXPECT_LT(std::abs(r->rows[0].fx_error_percent), 10.0);
}

TEST(Study, JointRowsShowWhatTheLidarAddsToEstimatedIntrinsics) {
  sim::StudyOptions o = Small(4);
  o.tests = {2};
  o.noise_px = {0.5};
  o.intrinsics = sim::StudyIntrinsics::kJoint;
  const auto r = sim::RunStudy(o);
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->rows.size(), 4u * 3u);  // trials x (refine, joint, icp)
  std::vector<double> refine, joint;
  for (const sim::StudyRow& row : r->rows) {
    if (!row.usable) continue;
    if (row.method == "refine") refine.push_back(row.translation_mm);
    if (row.method == "joint") {
      joint.push_back(row.translation_mm);
      EXPECT_LT(std::abs(row.fx_error_percent), 0.5) << row.trial;
    }
  }
  ASSERT_EQ(joint.size(), 4u);
  // The rings alone at 0.5 px of contour noise: tens of mm; with the lidar's circles a few.
  EXPECT_LT(3 * test::Percentile(joint, 0.5), test::Percentile(refine, 0.5));
}

TEST(Study, RefusesBadOptions) {
  sim::StudyOptions o = Small(0);
  auto r = sim::RunStudy(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.code(), StatusCode::kBadValue) << r.message();
  EXPECT_NE(r.message().find("--trials"), std::string::npos) << r.message();
  o = Small(1);
  o.tests = {3};
  r = sim::RunStudy(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.code(), StatusCode::kBadValue) << r.message();
  EXPECT_NE(r.message().find("--test"), std::string::npos) << r.message();
  o = Small(1);
  o.noise_px = {1.0, 2.0, 1.0};
  r = sim::RunStudy(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.code(), StatusCode::kBadValue) << r.message();
  EXPECT_NE(r.message().find("--noise"), std::string::npos) << r.message();
}

TEST(Study, WritesTheTableTheSummaryAndTheFigureAndKeepsAFolderInUse) {
  const auto r = sim::RunStudy(Small(2));
  ASSERT_TRUE(r.ok()) << r.message();
  test::TempDir dir;
  const fs::path out = dir / "study";
  ASSERT_TRUE(sim::WriteStudy(*r, out).ok());
  const std::string csv = test::ReadText(out / "study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 2);
  EXPECT_EQ(csv.rfind("test,camera_model,noise_px,trial,method,ok,", 0), 0u);
  const auto summary = nlohmann::json::parse(test::ReadText(out / "summary.json"));
  EXPECT_EQ(summary["format"], sim::kStudyFormat);
  ASSERT_EQ(summary["cells"].size(), 4u);  // 2 tests x 1 noise x 2 methods
  EXPECT_EQ(summary["cells"][0]["solved"], 2);
  EXPECT_GT(summary["cells"][0]["translation_mm"]["median"].get<double>(), 0.0);
  const auto png = ReadImage(out / "study.png", ImageColor::kColor);
  ASSERT_TRUE(png.ok()) << png.message();
  EXPECT_EQ(png->cols, 1120);
  EXPECT_GT(png->rows, 700);
  EXPECT_NE(sim::FormatStudyTable(sim::SummariseStudy(*r)).find("2 two-focal"), std::string::npos);

  const fs::path used = dir / "used";
  fs::create_directories(used);
  test::WriteText(used / "mine.txt", "keep me");
  const Status s = sim::WriteStudy(*r, used);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kWouldOverwrite) << s.message();
  EXPECT_NE(s.message().find(used.string()), std::string::npos) << s.message();
  EXPECT_EQ(test::ReadText(used / "mine.txt"), "keep me");
  EXPECT_FALSE(fs::exists(used / "study.csv"));
}

}  // namespace
}  // namespace ringcal
