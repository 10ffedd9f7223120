// The lidar side on every simulated lidar of today (sim/lidar_presets.h): the simulator produces
// what each sensor would, and the detector finds the hole in it. Full figures come from
// bench/lidar_models.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lidar/lidar_detector.h"
#include "lidar/point_grid.h"
#include "sim/lidar_presets.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"

namespace ringcal {
namespace {

// Tolerances a pose's hole must meet on every spinning preset, 3 sweeps a pose (the benchmark's
// medians are far inside them).
constexpr double kCentreMm = 15.0;
constexpr double kNormalDeg = 1.5;

sim::SimulationOptions OptionsFor(const std::string& lidar, int poses) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.lidar = *sim::LidarPreset(lidar);
  o.ground_height = 1.7;
  o.poses = poses;
  return o;
}

std::vector<Scan> Scans(const sim::SampledPose& pose, const sim::LidarModel& lidar, int n,
                        std::mt19937_64& rng) {
  std::vector<Scan> scans;
  for (int k = 0; k < n; ++k) scans.push_back(sim::SimulateScan(pose.scene, lidar, rng));
  return scans;
}

double CentreErrorMm(const lidar::LidarDetection& d, const sim::SampledPose& pose) {
  return 1000 * (d.centre - sim::BoardCentre(pose.scene.boards[0].T_lidar_board)).norm();
}

double NormalErrorDeg(const lidar::LidarDetection& d, const sim::SampledPose& pose) {
  const Eigen::Vector3d n = sim::BoardNormal(pose.scene.boards[0].T_lidar_board);
  return std::acos(std::clamp(d.normal.dot(n), -1.0, 1.0)) * 180 / M_PI;
}

// Every pose the options give is found within the tolerances from `scans` scans; returns the
// detections, pose by pose.
std::vector<lidar::LidarDetection> ExpectEveryHoleFound(const sim::SimulationOptions& o,
                                                        int scans) {
  std::mt19937_64 rng(o.seed);
  auto poses = sim::SamplePoses(o, rng);
  EXPECT_TRUE(poses.ok()) << o.lidar.name << ": " << poses.message();
  std::vector<lidar::LidarDetection> found;
  if (!poses) return found;
  for (const sim::SampledPose& pose : *poses) {
    const auto d =
        lidar::DetectLidarTarget(Scans(pose, o.lidar, scans, rng), sim::DatasetTarget(o.target));
    EXPECT_TRUE(d.usable) << o.lidar.name << " " << pose.id << ": " << d.verdict;
    if (d.usable) {
      EXPECT_LT(CentreErrorMm(d, pose), kCentreMm) << o.lidar.name << " " << pose.id;
      EXPECT_LT(NormalErrorDeg(d, pose), kNormalDeg) << o.lidar.name << " " << pose.id;
    }
    found.push_back(d);
  }
  return found;
}

int LayersAcross(const sim::SampledPose& pose, int min_beams) {
  return static_cast<int>(std::count_if(pose.beams_through_hole.begin(),
                                        pose.beams_through_hole.end(),
                                        [&](int n) { return n >= min_beams; }));
}

TEST(LidarPresets, KnowEveryModelAndRefuseOthersByName) {
  for (const std::string& name : sim::LidarPresetNames()) {
    auto m = sim::LidarPreset(name);
    ASSERT_TRUE(m.ok()) << name;
    std::string why;
    EXPECT_TRUE(m->Check(&why)) << name << ": " << why;
    EXPECT_EQ(m->name, name);
  }
  auto bad = sim::LidarPreset("hdl64");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("os1-128"), std::string::npos) << bad.message();
  EXPECT_EQ(sim::LidarPreset("vlp32c")->layers, 32);
  EXPECT_NEAR(sim::LidarPreset("hdl32e")->Elevation(0) * 180 / M_PI, -30.67, 1e-9);
}

TEST(LidarSimulation, SweepsAllAroundWithTheSensorsColumnsAndRingOrder) {
  // In a closed room every beam of a 360 deg sweep returns: layers x columns points.
  sim::LidarModel os1 = *sim::LidarPreset("os1-64");
  sim::Scene room;
  room.room = true;
  room.ground_height = 1.7;
  const Scan scan = sim::SimulateIdealScan(room, os1);
  EXPECT_EQ(scan.points.size(), 64u * 1024u);
  ASSERT_TRUE(scan.has_layer);
  // Ouster numbers its rings from the top: ring 0 is the highest beam.
  const auto top = std::max_element(scan.points.begin(), scan.points.end(), [](auto& a, auto& b) {
    return a.z / std::hypot(a.x, a.y) < b.z / std::hypot(b.x, b.y);
  });
  EXPECT_EQ(top->layer, 0);
  // A rosette has no layers, and its scans differ.
  const sim::LidarModel mid40 = *sim::LidarPreset("livox-mid40");
  std::mt19937_64 rng(1);
  const Scan a = sim::SimulateScan(room, mid40, rng), b = sim::SimulateScan(room, mid40, rng);
  EXPECT_FALSE(a.has_layer);
  EXPECT_GT(a.points.size(), 9000u);  // 0.1 s at 100,000 points a second, less the lost ones
  EXPECT_NE(a.points[0].x, b.points[0].x);
}

TEST(LidarModels, EverySpinningLidarFindsTheHoleWithAndWithoutARingField) {
  for (const std::string name : {"vlp16", "hdl32e", "vlp32c", "os1-64", "os1-128"}) {
    for (bool ring_field : {true, false}) {
      if (!ring_field && name != "vlp16" && name != "os1-128") continue;
      sim::SimulationOptions o = OptionsFor(name, 3);
      o.lidar.ring_field = ring_field;
      o.seed = 5;
      for (const auto& d : ExpectEveryHoleFound(o, 3)) EXPECT_GE(d.layers_on_hole, 2);
    }
  }
}

TEST(LidarModels, TwoLayersAcrossTheHoleAreEnoughAndOneIsRefused) {
  // VLP-16 layers are 2 deg apart: beyond 6 m only one or two cross a 0.46 m hole.
  sim::SimulationOptions o = OptionsFor("vlp16", 12);
  o.distance_min = 6.0;
  o.seed = 2;
  std::mt19937_64 rng(o.seed);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok()) << poses.message();
  int two = 0;
  for (const sim::SampledPose& pose : *poses) {
    if (LayersAcross(pose, o.min_beams_through_hole) != 2) continue;
    ++two;
    const auto d =
        lidar::DetectLidarTarget(Scans(pose, o.lidar, 3, rng), sim::DatasetTarget(o.target));
    ASSERT_TRUE(d.usable) << pose.id << ": " << d.verdict;
    EXPECT_GE(d.layers_on_hole, 2);  // a layer that grazes the hole by a beam or two counts too
    EXPECT_LT(CentreErrorMm(d, pose), kCentreMm) << pose.id;
  }
  EXPECT_GE(two, 2);  // the test saw such poses

  o.poses = 2;
  o.faults.few_layers = 2;
  rng.seed(4);
  poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok()) << poses.message();
  for (const sim::SampledPose& pose : *poses) {
    EXPECT_EQ(LayersAcross(pose, o.min_beams_through_hole), 1);
    const auto d =
        lidar::DetectLidarTarget(Scans(pose, o.lidar, 3, rng), sim::DatasetTarget(o.target));
    EXPECT_FALSE(d.usable);
    EXPECT_EQ(d.code, ReasonCode::kTooFewLayers) << d.verdict;
    // The layer counted, as the user reads it.
    EXPECT_NE(d.verdict.find("1 layer crosses the hole"), std::string::npos) << d.verdict;
  }
}

TEST(LidarModels, BeamsLostOnTheRingDoNotScatterTheBorder) {
  // A third of the ring's returns lost: every lost beam is a gap in its layer, inside the ring.
  sim::SimulationOptions o = OptionsFor("paper", 4);
  o.lidar.dark_dropout = 0.3;
  o.ground_height = 0.5;
  o.seed = 3;
  EXPECT_EQ(ExpectEveryHoleFound(o, 10).size(), 4u);
}

// A non-repetitive lidar's integrated scans (no layers): the hole is the empty disc in the
// board's points.
TEST(LidarModels, ARosetteFindsTheHoleAsTheEmptyDiscOfTheBoard) {
  sim::SimulationOptions o = OptionsFor("livox-mid40", 4);
  o.seed = 6;
  // 10 scans of 0.1 s: 1 s of the rosette.
  const auto found = ExpectEveryHoleFound(o, 10);
  ASSERT_EQ(found.size(), 4u);
  for (const auto& d : found) {
    EXPECT_EQ(d.layers_on_hole, 0);
    // The reported sigma is of the size of the error: neither zero nor centimetres.
    const double sigma_mm = 1000 * std::sqrt(d.centre_covariance.trace());
    EXPECT_GT(sigma_mm, 0.2);
    EXPECT_LT(sigma_mm, 10.0);
  }
  std::mt19937_64 rng(o.seed);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  // A wrong hole size in the manifest is told apart here too.
  TargetSpec wrong = sim::DatasetTarget(o.target);
  wrong.inner_radius = 0.17;
  const auto misfit = lidar::DetectLidarTarget(Scans((*poses)[0], o.lidar, 10, rng), wrong);
  EXPECT_FALSE(misfit.usable) << misfit.verdict;
}

// An Avia integrated 0.5 s: poses whose hole lies where the rosette's tracks run far apart (seed
// 20 has two) are found from the beams that went through the hole to the wall, within the
// tolerances. With nothing behind the board to return the beams through, the same poses are found
// from the board points alone or refused, never found wrong.
TEST(LidarModels, AnAviaFindsThinlySweptHolesFromTheBeamsThroughThem) {
  sim::SimulationOptions o = OptionsFor("livox-avia", 8);
  o.seed = 20;
  const auto found = ExpectEveryHoleFound(o, 5);
  EXPECT_EQ(found.size(), 8u);
  o.wall_distance = 2 * o.lidar.max_range;  // beyond the lidar's reach: the beams through are lost
  std::mt19937_64 rng(o.seed);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  int used = 0;
  for (const sim::SampledPose& pose : *poses) {
    const auto d =
        lidar::DetectLidarTarget(Scans(pose, o.lidar, 5, rng), sim::DatasetTarget(o.target));
    if (!d.usable) continue;
    ++used;
    EXPECT_LT(CentreErrorMm(d, pose), kCentreMm) << pose.id;
  }
  EXPECT_GE(used, 4);
}

TEST(PointGrid, ConnectedPartsJoinNearPointsAndKeepFarOnesApart) {
  std::vector<lidar::Beam> beams;
  for (int i = 0; i < 50; ++i) {
    lidar::Beam b;
    b.point = Eigen::Vector3d(5.0, 0.01 * i, 0.0);  // a row 1 cm apart
    beams.push_back(b);
  }
  for (int i = 0; i < 20; ++i) {
    lidar::Beam b;
    b.point = Eigen::Vector3d(5.0, 2.5 + 0.01 * i, 0.0);  // 2 m beyond the row's end
    beams.push_back(b);
  }
  std::vector<const lidar::Beam*> points;
  for (const auto& b : beams) points.push_back(&b);
  const auto parts = lidar::ConnectedParts(points, 0.4);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].size(), 50u);
  EXPECT_EQ(parts[1].size(), 20u);
  EXPECT_EQ(lidar::ConnectedParts(points, 2.01).size(), 1u);
}

}  // namespace
}  // namespace ringcal
