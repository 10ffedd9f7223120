// The lidar side against the simulator's truth, on a small set of poses (the full figures come
// from bench/lidar_accuracy.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lidar/lidar_detector.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"
#include "test_util.h"

namespace ringcal {
namespace {

// Tolerances of the accuracy tests (issue acceptance at default noise, 10 scans a pose).
constexpr double kCentreMedianMm = 5.0;
constexpr double kCentreP95Mm = 15.0;
constexpr double kNormalMedianDeg = 0.5;
constexpr double kNormalP95Deg = 1.5;

using test::Percentile;

struct Errors {
  std::vector<double> centre_mm, normal_deg;
  int failed = 0;
};

Errors Measure(const sim::SimulationOptions& base, int seeds, const lidar::LidarDetectionOptions& d,
               const TargetSpec& target = {}) {
  Errors e;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::SimulationOptions o = base;
    o.seed = static_cast<uint64_t>(seed);
    std::mt19937_64 rng(o.seed);
    auto poses = sim::SamplePoses(o, rng);
    EXPECT_TRUE(poses.ok()) << poses.message();
    if (!poses) return e;
    for (const sim::SampledPose& pose : *poses) {
      std::vector<Scan> scans;
      for (int k = 0; k < o.scans_per_pose; ++k)
        scans.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
      const lidar::LidarDetection det = lidar::DetectLidarTarget(scans, target, d);
      if (!det.usable) {
        ++e.failed;
        ADD_FAILURE() << "seed " << seed << " " << pose.id << ": " << det.verdict;
        continue;
      }
      const Rigid3& T = pose.scene.boards[0].T_lidar_board;
      e.centre_mm.push_back(1000 * (det.centre - sim::BoardCentre(T)).norm());
      e.normal_deg.push_back(std::acos(std::clamp(det.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) *
                             180 / M_PI);
    }
  }
  return e;
}

TEST(LidarDetection, RecoversTheHoleCircleWithinTheAcceptanceTolerances) {
  const Errors e = Measure(sim::SimulationOptions::Default(), 4, {});
  EXPECT_EQ(e.failed, 0);
  ASSERT_EQ(e.centre_mm.size(), 32u);
  EXPECT_LE(Percentile(e.centre_mm, 0.5), kCentreMedianMm);
  EXPECT_LE(Percentile(e.centre_mm, 0.95), kCentreP95Mm);
  EXPECT_LE(Percentile(e.normal_deg, 0.5), kNormalMedianDeg);
  EXPECT_LE(Percentile(e.normal_deg, 0.95), kNormalP95Deg);
}

TEST(LidarDetection, EdgeBiasCorrectionRemovesTheInwardBias) {
  lidar::LidarDetectionOptions raw;
  raw.correct_edge_bias = false;
  const Errors without = Measure(sim::SimulationOptions::Default(), 2, raw);
  const Errors with = Measure(sim::SimulationOptions::Default(), 2, {});
  ASSERT_FALSE(without.centre_mm.empty());
  ASSERT_FALSE(with.centre_mm.empty());
  const double m_without = Percentile(without.centre_mm, 0.5),
               m_with = Percentile(with.centre_mm, 0.5);
  // Raw border points lie inside the board: the known-radius circle is pushed off the centre.
  EXPECT_GT(m_without, 2.0 * m_with) << "without " << m_without << " mm, with " << m_with << " mm";
}

TEST(LidarDetection, FindsTheTargetBesideAWallTheGroundAndAHoleLessBoard) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 6;
  o.faults.second_board = 6;  // every pose has a plain board beside the target
  o.scans_per_pose = 5;
  // Layers tilted 2 deg down: the lowest meets the ground (0.5 m below) at some 9 m, before the
  // wall at 15 m.
  o.lidar.elevation_offset_deg = -2.0;
  {
    std::mt19937_64 rng(1);
    auto poses = sim::SamplePoses(o, rng);
    ASSERT_TRUE(poses.ok()) << poses.message();
    int ground = 0;
    for (const ScanPoint& p : sim::SimulateScan((*poses)[0].scene, o.lidar, rng).points)
      ground += std::abs(p.z + 0.5f) < 0.1f;
    ASSERT_GT(ground, 50) << "the ground is not in the lidar's view";
  }
  const Errors e = Measure(o, 2, {});
  EXPECT_EQ(e.failed, 0);
  ASSERT_EQ(e.centre_mm.size(), 12u);
  EXPECT_LE(Percentile(e.centre_mm, 1.0), kCentreP95Mm);  // the target, not the distractor
}

TEST(LidarDetection, LayersFromElevationGiveTheSameResultAsTheRingField) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 3;
  std::mt19937_64 rng(5);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  for (const sim::SampledPose& pose : *poses) {
    std::vector<Scan> with, without;
    for (int k = 0; k < 4; ++k) {
      with.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
      without.push_back(with.back());
      without.back().has_layer = false;
      for (ScanPoint& p : without.back().points) p.layer = -1;
    }
    const auto a = lidar::DetectLidarTarget(with, {});
    const auto b = lidar::DetectLidarTarget(without, {});
    ASSERT_TRUE(a.usable && b.usable) << a.verdict << " / " << b.verdict;
    EXPECT_EQ(b.layers, o.lidar.layers);
    EXPECT_LT((a.centre - b.centre).norm(), 1e-9);
    EXPECT_LT((a.normal - b.normal).norm(), 1e-9);
  }
}

TEST(LidarDetection, VerdictsSayWhyAPoseCannotBeUsed) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 2;
  o.faults.few_layers = 1;
  std::mt19937_64 rng(3);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  for (const sim::SampledPose& pose : *poses) {
    std::vector<Scan> scans;
    for (int k = 0; k < 5; ++k) scans.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
    const auto det = lidar::DetectLidarTarget(scans, {});
    if (pose.faults.few_layers) {
      EXPECT_FALSE(det.usable);
      EXPECT_EQ(det.code, ReasonCode::kTooFewLayers) << det.verdict;
      EXPECT_EQ(det.layers_on_hole, 1) << det.verdict;  // the fault lets one layer through
    } else {
      EXPECT_TRUE(det.usable) << det.verdict;
      // A wrong target size in the manifest is told apart.
      TargetSpec wrong;
      wrong.inner_radius = 0.19;
      const auto misfit = lidar::DetectLidarTarget(scans, wrong);
      EXPECT_FALSE(misfit.usable);
      EXPECT_EQ(misfit.code, ReasonCode::kSizeMisfit) << misfit.verdict;
    }
  }
  // No target at all: only the wall.
  sim::Scene empty;
  std::vector<Scan> scans = {sim::SimulateScan(empty, o.lidar, rng)};
  const auto none = lidar::DetectLidarTarget(scans, {});
  EXPECT_FALSE(none.usable);
  EXPECT_EQ(none.code, ReasonCode::kNoTarget) << none.verdict;
  const auto nothing = lidar::DetectLidarTarget({}, {});
  EXPECT_FALSE(nothing.usable);
}

TEST(LidarDetection, ARegionOfInterestKeepsOrExcludesTheTarget) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 1;
  std::mt19937_64 rng(12);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  std::vector<Scan> scans;
  for (int k = 0; k < 5; ++k) scans.push_back(sim::SimulateScan((*poses)[0].scene, o.lidar, rng));
  const Eigen::Vector3d c = sim::BoardCentre((*poses)[0].scene.boards[0].T_lidar_board);
  lidar::LidarDetectionOptions around;
  around.roi = LidarBox{{c.x() - 1, c.y() - 1, c.z() - 1}, {c.x() + 1, c.y() + 1, c.z() + 1}};
  const auto inside = lidar::DetectLidarTarget(scans, {}, around);
  ASSERT_TRUE(inside.usable) << inside.verdict;
  EXPECT_LT((inside.centre - c).norm(), 0.015);
  lidar::LidarDetectionOptions elsewhere;
  elsewhere.roi = LidarBox{{0, 20, -1}, {5, 25, 1}};
  const auto outside = lidar::DetectLidarTarget(scans, {}, elsewhere);
  EXPECT_FALSE(outside.usable);
  EXPECT_EQ(outside.code, ReasonCode::kRegionEmpty) << outside.verdict;
}

TEST(LidarDetection, ReportsBorderPointsWithResidualsAndWeights) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 1;
  std::mt19937_64 rng(9);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  std::vector<Scan> scans;
  for (int k = 0; k < 10; ++k) scans.push_back(sim::SimulateScan((*poses)[0].scene, o.lidar, rng));
  const auto det = lidar::DetectLidarTarget(scans, {});
  ASSERT_TRUE(det.usable) << det.verdict;
  EXPECT_EQ(det.layers_on_hole, 4);
  EXPECT_EQ(det.border.size(), 2u * 4 * 10);  // two sides, four layers, ten scans
  for (const auto& b : det.border) {
    EXPECT_GE(b.weight, 0.0);
    EXPECT_LE(b.weight, 1.0);
    EXPECT_LT(b.residual, 0.05);
  }
  EXPECT_GT(det.board_points.size(), 200u);
  EXPECT_NEAR(det.free_radius, 0.23, 0.01);
  // The reported 1-sigma of the centre is of the size of the errors seen (mm, not cm or um).
  const double sigma = std::sqrt(det.centre_covariance.trace());
  EXPECT_GT(sigma, 0.0002);
  EXPECT_LT(sigma, 0.02);
}

}  // namespace
}  // namespace ringcal
