// The text summary of a calibration (the CLI's output, the workbench's Results dock, the report):
// numbers only where there are some.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "pipeline/summary_text.h"

namespace ringcal::pipeline {
namespace {

// The line of the pose table that starts with `id`.
std::string PoseLine(const std::string& text, const std::string& id) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(id + " ", 0) == 0) return line;
  return {};
}

TEST(SummaryText, TheSolvedLineCountsTheUsedPosesAndNamesThoseLeftOut) {
  extrinsic::CalibrateSummary s;
  for (const char* id : {"p01", "p02", "p03", "p04"}) {
    extrinsic::PoseVerdict v;
    v.id = id;
    v.used = std::string(id) != "p02" && std::string(id) != "p04";
    s.poses.push_back(v);
  }
  s.residual_rms = 1.0754321;  // m: a residual of metres, written whole
  EXPECT_EQ(SolvedLine(s), "solved from 2 of 4 poses (p02, p04 left out): residual 1075.43 mm");
  for (auto& v : s.poses) v.used = true;
  s.residual_rms = 0.00253;
  EXPECT_EQ(SolvedLine(s), "solved from 4 of 4 poses: residual 2.53 mm");
}

TEST(SummaryText, APoseWithoutAResidualOrALeaveOneOutShowsADash) {
  extrinsic::CalibrateSummary s;
  s.outcome = extrinsic::CalibrateSummary::Outcome::kOk;
  extrinsic::PoseVerdict judged;
  judged.id = "p01";
  judged.residual_rms = 0.0042;
  judged.loo_translation = 0.0013;
  judged.loo_rotation = 0.02 * M_PI / 180;
  judged.loo_computed = true;
  extrinsic::PoseVerdict unchecked = judged;
  unchecked.id = "p02";
  unchecked.loo_computed = false;
  s.poses = {judged, unchecked};
  CalibrationResult r;
  r.poses = {{"p01", true, 0.0042, "", ReasonCode::kOk, ""},
             {"p02", true, 0.0042, "", ReasonCode::kOk, ""},
             {"p03", false, 0, "lidar: no board", ReasonCode::kDisagrees, ""}};
  const std::string text = FormatSummary(s, r);

  std::istringstream p01(PoseLine(text, "p01"));
  std::string id, used, rms, loo_mm, loo_deg;
  p01 >> id >> used >> rms >> loo_mm >> loo_deg;
  EXPECT_EQ(used + " " + rms + " " + loo_mm + " " + loo_deg, "yes 4.20 1.30 0.020") << text;
  std::istringstream p02(PoseLine(text, "p02"));
  p02 >> id >> used >> rms >> loo_mm >> loo_deg;
  EXPECT_EQ(rms + " " + loo_mm + " " + loo_deg, "4.20 - -") << text;
  // Never in the solve: no residual either, and the reason instead of "ok".
  std::istringstream p03(PoseLine(text, "p03"));
  std::string verdict;
  p03 >> id >> used >> rms >> loo_mm >> loo_deg;
  std::getline(p03, verdict);
  EXPECT_EQ(used + " " + rms + " " + loo_mm + " " + loo_deg, "no - - -") << text;
  EXPECT_EQ(verdict, "  lidar: no board") << text;

  // Cut for the workbench's dock, by characters (an "é" is two bytes), with an ellipsis; a
  // reason that fits is left whole.
  r.poses[2].reason = "caméra: the ring looks partly hidden";
  const std::string cut = FormatSummary(s, r, true, 10);
  EXPECT_NE(PoseLine(cut, "p03").find("  caméra: t\u2026"), std::string::npos) << cut;
  r.poses[2].reason = "lidar: ok?";
  EXPECT_NE(PoseLine(FormatSummary(s, r, true, 10), "p03").find("  lidar: ok?"), std::string::npos);
}

// The next pose in words: straight ahead when its bearing reads 0 to the degree.
TEST(SummaryText, TheNextPoseSaysStraightAheadForABoardInFrontOfTheLidar) {
  extrinsic::NextPoseHint h;
  h.distance = 2.7;
  h.bearing = 0.3 * M_PI / 180;
  const std::string ahead = DescribeNextPose(h);
  EXPECT_NE(ahead.find("straight ahead"), std::string::npos) << ahead;
  EXPECT_EQ(ahead.find("0 deg left"), std::string::npos) << ahead;
  h.bearing = -20 * M_PI / 180;
  const std::string right = DescribeNextPose(h);
  EXPECT_NE(right.find("20 deg right"), std::string::npos) << right;
}

}  // namespace
}  // namespace ringcal::pipeline
