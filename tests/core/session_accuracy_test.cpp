// The session's accuracy statement on a simulated rig, against what the truth and fresh poses
// show: the leave-one-out prediction error, the 1-sigma at range, the next-pose hint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "camera/projection.h"
#include "io/result.h"
#include "pipeline/session.h"
#include "pipeline/summary_text.h"
#include "sim/simulator.h"
#include "test_util.h"

namespace ringcal {
namespace {

// Fourteen poses of the simulator's default rig: the first eight calibrate, the other six are
// fresh poses on which the result's real prediction error is measured.
TEST(SessionAccuracy, LeaveOneOutPredictsTheErrorOnFreshPoses) {
  test::TempDir dir;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.seed = 31;
  o.poses = 14;
  o.scans_per_pose = 3;
  auto sim = sim::SimulateDataset(o, dir / "ds");
  ASSERT_TRUE(sim.ok()) << sim.message();
  auto session = pipeline::Session::Open(sim->dataset, {}, {}, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  ASSERT_TRUE(session->Detect());
  std::vector<std::string> ids;
  for (const pipeline::PoseState& p : session->poses())
    if (p.Usable()) ids.push_back(p.id);
  ASSERT_GE(ids.size(), 12u);
  const std::set<std::string> used(ids.begin(), ids.begin() + 8);
  for (const std::string& id : ids)
    if (!used.count(id)) session->Reject(id);
  const auto out = session->Solve();
  ASSERT_TRUE(out.result && out.result->accuracy) << out.summary.message;
  const extrinsic::Accuracy& a = *out.result->accuracy;
  EXPECT_EQ(a.predicted_poses, 8);

  const Intrinsics& k = session->intrinsics();
  double e2 = 0, px2 = 0;
  int n = 0;
  for (const pipeline::PoseState& p : session->poses()) {
    if (!p.Usable() || used.count(p.id)) continue;
    const Eigen::Vector3d predicted = out.result->T_camera_lidar * p.lidar.centre;
    e2 += (predicted - p.camera.centre).squaredNorm();
    px2 += (ProjectPoint(k, predicted) - ProjectPoint(k, p.camera.centre)).squaredNorm();
    ++n;
  }
  const double fresh = std::sqrt(e2 / n), fresh_px = std::sqrt(px2 / n);
  // Eight poses left out one at a time against six fresh ones: within 2.5 times either way (a
  // statement 10 times off fails, in both directions).
  EXPECT_GT(a.prediction_rms, fresh / 2.5) << a.prediction_rms << " vs " << fresh;
  EXPECT_LT(a.prediction_rms, fresh * 2.5) << a.prediction_rms << " vs " << fresh;
  EXPECT_GT(a.prediction_px_rms, fresh_px / 2.5) << a.prediction_px_rms << " vs " << fresh_px;
  EXPECT_LT(a.prediction_px_rms, fresh_px * 2.5) << a.prediction_px_rms << " vs " << fresh_px;

  // The 1-sigma at range: a ray's misplacement grows with the range (the rotation's share), and
  // the summary says both, with the hint.
  ASSERT_EQ(a.ranges.size(), extrinsic::kAccuracyRanges.size());
  EXPECT_GT(a.ranges.back().ray_m, a.ranges.front().ray_m);
  ASSERT_TRUE(out.summary.next_pose.has_value());
  EXPECT_LT(out.summary.next_pose->sigma_after, out.summary.next_pose->sigma_now);
  const std::string text = pipeline::FormatSummary(out.summary, *out.result);
  EXPECT_NE(text.find("prediction (leave-one-out, 8 poses)"), std::string::npos) << text;
  EXPECT_NE(text.find("1-sigma at     5 m"), std::string::npos) << text;
  EXPECT_NE(text.find("next pose: camera"), std::string::npos) << text;

  // The result file keeps the statement.
  ASSERT_TRUE(WriteResult(*out.result, dir / "r.json").ok());
  const auto back = ReadResult(dir / "r.json");
  ASSERT_TRUE(back.ok() && back->accuracy) << back.message();
  EXPECT_EQ(back->accuracy->predicted_poses, 8);
  EXPECT_DOUBLE_EQ(back->accuracy->prediction_rms, a.prediction_rms);
  ASSERT_EQ(back->accuracy->ranges.size(), 4u);
  EXPECT_DOUBLE_EQ(back->accuracy->ranges[2].image_px, a.ranges[2].image_px);
}

}  // namespace
}  // namespace ringcal
