// The lidar's region of interest from the manifest: a box for every pose (lidar.roi) or for one
// (lidar_roi), read and written back, refused when malformed, and what it does to the sample.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/status.h"
#include "io/dataset.h"
#include "io/scan_io.h"
#include "pipeline/detections_json.h"
#include "pipeline/pose_regions.h"
#include "pipeline/session.h"
#include "sim/lidar_presets.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

const fs::path kSample = test::DataDir() / "../../resources/sample";

LidarBox Around(const Eigen::Vector3d& c, double half) {
  LidarBox box;
  for (int i = 0; i < 3; ++i) box.min[i] = c[i] - half, box.max[i] = c[i] + half;
  return box;
}

TEST(LidarRoi, ABoxAroundTheBoardKeepsItsCircleAndOneElsewhereSaysSo) {
  auto clean = pipeline::Session::Open(kSample, {}, {}, nullptr);
  ASSERT_TRUE(clean.ok()) << clean.message();
  clean->Detect();
  const Eigen::Vector3d centre = clean->poses()[0].lidar.centre;

  test::TempDir dir;
  fs::copy(kSample, dir.path(), fs::copy_options::recursive);
  auto dataset = ReadDatasetManifest(dir.path());
  ASSERT_TRUE(dataset.ok()) << dataset.message();
  dataset->lidar.roi = Around(Eigen::Vector3d(0, 40, 0), 1);  // nothing there
  dataset->poses[0].lidar_roi = Around(centre, 1.0);          // p01's board, and only it
  ASSERT_TRUE(WriteDatasetManifest(*dataset, dir / "dataset.yaml").ok());

  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(dir.path(), {}, {}, &warnings);
  ASSERT_TRUE(session.ok()) << session.message();
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  ASSERT_TRUE(session->dataset().lidar.roi.has_value());
  const LidarBox& read = *session->dataset().poses[0].lidar_roi;  // to the 15 digits written
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(read.min[i], centre[i] - 1.0, 1e-12);
    EXPECT_NEAR(read.max[i], centre[i] + 1.0, 1e-12);
  }
  session->Detect();
  const pipeline::PoseState& p01 = session->poses()[0];
  ASSERT_TRUE(p01.lidar.usable) << p01.Verdict();
  EXPECT_LT((p01.lidar.centre - centre).norm(), 0.005);
  for (size_t i = 1; i < session->poses().size(); ++i)
    EXPECT_EQ(session->poses()[i].lidar.code, ReasonCode::kRegionEmpty)
        << session->poses()[i].lidar.verdict;

  // A pose's box changed in the session: only that pose is detected again, inside the new box.
  ASSERT_TRUE(session->SetLidarRoi("p02", Around(clean->poses()[1].lidar.centre, 1.0)));
  EXPECT_FALSE(session->poses()[1].detected);
  EXPECT_TRUE(session->poses()[2].detected);
  session->Detect();
  EXPECT_TRUE(session->poses()[1].lidar.usable) << session->poses()[1].Verdict();
  ASSERT_TRUE(session->SetLidarRoi("p02", std::nullopt));  // back to the dataset's lidar.roi
  session->Detect();
  EXPECT_FALSE(session->poses()[1].lidar.usable);
  EXPECT_FALSE(session->SetLidarRoi("p99", std::nullopt));

  const auto json = nlohmann::json::parse(pipeline::DetectionsToJson(*session));
  EXPECT_NEAR(json["poses"][0]["lidar"]["roi"]["min"][0].get<double>(), centre.x() - 1.0, 1e-12);
  EXPECT_EQ(json["poses"][1]["lidar"]["roi"]["max"][1].get<double>(), 41.0);
}

TEST(LidarRoi, MalformedBoxesAreRefusedNamingTheKey) {
  test::TempDir dir;
  test::WriteText(dir / "a.png", "x");
  test::WriteText(dir / "a.pcd", "x");
  const char* bad[] = {"[1, 2, 3]",
                       "{min: [0, 0, 0]}",
                       "{min: [0, 0], max: [1, 1, 1]}",
                       "{min: [0, 0, 0], max: [1, 1, .nan]}",
                       "{min: [0, 0, 0], max: [1, 0, 1]}",
                       "{min: [0, a, 0], max: [1, 1, 1]}"};
  for (const char* box : bad) {
    for (const bool per_pose : {false, true}) {
      std::string manifest = "format: ringcal-dataset/1\n";
      if (!per_pose) manifest += std::string("lidar:\n  roi: ") + box + "\n";
      manifest += "poses:\n  - id: a\n    image: a.png\n    scans: [a.pcd]\n";
      if (per_pose) manifest += std::string("    lidar_roi: ") + box + "\n";
      test::WriteText(dir / "dataset.yaml", manifest);
      auto d = ReadDatasetManifest(dir.path());
      ASSERT_FALSE(d.ok()) << box;
      EXPECT_NE(d.message().find("dataset.yaml"), std::string::npos) << d.message();
      EXPECT_NE(d.message().find(per_pose ? "pose 'a': lidar_roi" : "lidar.roi"), std::string::npos)
          << d.message();
      EXPECT_EQ(d.code(), StatusCode::kBadValue) << d.message();
    }
  }
}

// The box the workbench sets when the user picks the target in the 3D view: around the point
// picked, as wide as the board's diagonal and the margin each way, so that the sample's board is
// found again inside a box around a point picked near its hole.
TEST(LidarRoi, TheBoxAroundAPickedPointHoldsTheWholeBoard) {
  TargetSpec t;
  t.board_width = 0.8, t.board_height = 0.6;  // half-diagonal 0.5 m
  const LidarBox box = pipeline::BoxAroundTarget(t, Eigen::Vector3d(4, -1, 0.5));
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(box.max[i] - box.min[i], 2 * (0.5 + pipeline::kPickedBoxMargin), 1e-12) << i;
  EXPECT_NEAR(box.min[0], 4 - 0.6, 1e-12);
  EXPECT_NEAR(box.max[2], 0.5 + 0.6, 1e-12);

  auto clean = pipeline::Session::Open(kSample, {}, {}, nullptr);
  ASSERT_TRUE(clean.ok()) << clean.message();
  clean->Detect();
  const lidar::LidarDetection& found = clean->poses()[0].lidar;
  ASSERT_TRUE(found.usable);
  const Eigen::Vector3d near_hole = found.centre + 0.05 * found.normal.unitOrthogonal();
  auto boxed = pipeline::Session::Open(kSample, {}, {}, nullptr);
  ASSERT_TRUE(boxed.ok());
  ASSERT_TRUE(boxed->SetLidarRoi(boxed->dataset().poses[0].id,
                                 pipeline::BoxAroundTarget(boxed->dataset().target, near_hole)));
  boxed->Detect();
  ASSERT_TRUE(boxed->poses()[0].lidar.usable) << boxed->poses()[0].lidar.verdict;
  EXPECT_LT((boxed->poses()[0].lidar.centre - found.centre).norm(), 0.005);
}

// A click in the ring's hole: the view picks what lies behind the target (here a point 2 m behind
// it along the ray, where a wall would be), and the point the click means is the target's, on the
// ray at the board's depth. A click on the board itself, or for a chessboard, is the point picked.
TEST(LidarRoi, AClickInTheHoleMeansTheTargetNotTheWallBehind) {
  auto session = pipeline::Session::Open(kSample, {}, {}, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  session->Detect();
  const lidar::LidarDetection& found = session->poses()[0].lidar;
  ASSERT_TRUE(found.usable);
  auto scan = ReadScan(kSample / session->dataset().poses[0].scans[0]);
  ASSERT_TRUE(scan.ok()) << scan.message();
  std::vector<Eigen::Vector3d> points;
  for (const ScanPoint& p : scan->points) points.emplace_back(p.x, p.y, p.z);
  const TargetSpec& target = session->dataset().target;
  // The view's camera above and behind the lidar, looking through the hole, 3 cm off its centre.
  const Eigen::Vector3d eye(-2, 0.5, 1.5);
  const Eigen::Vector3d aim = found.centre + 0.03 * found.normal.unitOrthogonal();
  const Eigen::Vector3d wall = aim + 2.0 * (aim - eye).normalized();
  const Eigen::Vector3d meant = pipeline::TargetAlongRay(points, eye, wall, target);
  EXPECT_LT((meant - aim).norm(), 0.05) << meant.transpose() << " against " << aim.transpose();
  const LidarBox box = pipeline::BoxAroundTarget(target, meant);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(box.min[i], found.centre[i] - target.outer_radius);
    EXPECT_GT(box.max[i], found.centre[i] + target.outer_radius);
  }

  // On the board: nothing in front of the point picked.
  std::optional<Eigen::Vector3d> on_board;
  for (const Eigen::Vector3d& p : points)
    if (std::abs((p - found.centre).norm() - 0.3) < 0.02) on_board = p;
  ASSERT_TRUE(on_board.has_value());
  EXPECT_EQ(pipeline::TargetAlongRay(points, eye, *on_board, target), *on_board);
  // The ground alone, 20 cm below the point picked, which the ray does not reach before it:
  // beside the ray, not around it.
  std::vector<Eigen::Vector3d> ground;
  for (double x = 0; x < 8; x += 0.05)
    for (double y = -1; y < 3; y += 0.05) ground.emplace_back(x, y, wall.z() - 0.2);
  EXPECT_EQ(pipeline::TargetAlongRay(ground, eye, wall, target), wall);
  TargetSpec chessboard = target;
  chessboard.type = TargetType::kChessboard;
  EXPECT_EQ(pipeline::TargetAlongRay(points, eye, wall, chessboard), wall);
}

// The same on the dense lidars, where a click in the hole is likeliest to reach the wall behind:
// a 128-layer sweep and the Avia's rosette, the ground 1.7 m below, the simulator's wall 15 m
// away. The view looks from behind and above the lidar through each hole's centre; the point
// picked is the scan point behind the board nearest that ray (the wall's, or the ground's).
TEST(LidarRoi, AClickInTheHoleMeansTheTargetOnDenseLidars) {
  for (const auto& [name, scans] : {std::pair<std::string, int>{"os1-128", 1}, {"livox-avia", 5}}) {
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    o.lidar = *sim::LidarPreset(name);
    o.ground_height = 1.7;
    o.poses = 3;
    std::mt19937_64 rng(o.seed);
    auto poses = sim::SamplePoses(o, rng);
    ASSERT_TRUE(poses.ok()) << name << ": " << poses.message();
    const TargetSpec target = sim::DatasetTarget(o.target);
    for (const sim::SampledPose& pose : *poses) {
      std::vector<Eigen::Vector3d> points;
      for (int k = 0; k < scans; ++k)
        for (const ScanPoint& p : sim::SimulateScan(pose.scene, o.lidar, rng).points)
          points.emplace_back(p.x, p.y, p.z);
      const Eigen::Vector3d c = sim::BoardCentre(pose.scene.boards[0].T_lidar_board);
      const Eigen::Vector3d eye(-1.5, 0.3, 1.0);
      const Eigen::Vector3d d = (c - eye).normalized();
      Eigen::Vector3d behind = c + 2.0 * d;
      double nearest = 0.05;  // m from the ray: what the view's picker would take
      for (const Eigen::Vector3d& p : points) {
        const double depth = (p - eye).dot(d);
        const double off = ((p - eye) - depth * d).norm();
        if (depth > (c - eye).dot(d) + 0.3 && off < nearest) nearest = off, behind = p;
      }
      const Eigen::Vector3d meant = pipeline::TargetAlongRay(points, eye, behind, target);
      EXPECT_LT((meant - c).norm(), 0.1) << name << " " << pose.id << ": " << meant.transpose()
                                         << " against the hole's centre " << c.transpose();
    }
  }
}

}  // namespace
}  // namespace ringcal
