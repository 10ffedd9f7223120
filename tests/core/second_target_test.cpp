// A second target (ring and hole) beside the first, simulated: neither sensor guesses which one
// is the target, and regions of interest around the true one bring the pose back, measured as
// well as a clean pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/dataset.h"
#include "pipeline/session.h"
#include "region_scenes.h"
#include "sim/simulator.h"
#include "test_util.h"

namespace ringcal {
namespace {

TEST(SecondTarget, NeitherSensorGuessesAndRegionsAroundTheTargetBringThePoseBack) {
  test::TempDir dir;
  const sim::SimulationOptions o = test::SecondTargetOptions();
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "ds").ok());
  const auto truth = nlohmann::json::parse(test::ReadText(dir / "ds/truth_poses.json"));

  auto before = pipeline::Session::Open(dir / "ds", {}, {}, nullptr);
  ASSERT_TRUE(before.ok()) << before.message();
  before->Detect();
  int faulty = 0, lidar_refused = 0;
  for (size_t i = 0; i < before->poses().size(); ++i) {
    const pipeline::PoseState& p = before->poses()[i];
    if (truth["poses"][i]["fault"].get<std::string>().find("second target") == std::string::npos) {
      EXPECT_TRUE(p.Usable()) << p.id << ": " << p.Verdict();
      continue;
    }
    ++faulty;
    EXPECT_FALSE(p.Usable()) << p.id;
    // The camera sees both rings; the lidar, both holes where enough layers cross each.
    // Each refusal says a region would choose, naming the manifest's key for it.
    EXPECT_TRUE(p.camera.needs_region) << p.camera.verdict;
    EXPECT_EQ(p.camera.code, ReasonCode::kSeveralTargets) << p.camera.verdict;
    EXPECT_NE(p.camera.verdict.find("image_roi"), std::string::npos) << p.camera.verdict;
    if (!p.lidar.usable) {
      EXPECT_TRUE(p.lidar.needs_region) << p.lidar.verdict;
      EXPECT_EQ(p.lidar.code, ReasonCode::kSeveralTargets) << p.lidar.verdict;
      EXPECT_NE(p.lidar.verdict.find("lidar_roi"), std::string::npos) << p.lidar.verdict;
      ++lidar_refused;
    }
  }
  EXPECT_EQ(faulty, 3);
  EXPECT_GE(lidar_refused, 1);

  // Regions around the true target, from the simulator's truth.
  auto dataset = ReadDatasetManifest(dir / "ds");
  ASSERT_TRUE(dataset.ok());
  const Intrinsics& k = before->intrinsics();
  for (size_t i = 0; i < dataset->poses.size(); ++i) {
    const auto& t = truth["poses"][i];
    if (t["fault"].get<std::string>().empty()) continue;
    LidarBox box;
    for (int a = 0; a < 3; ++a) {
      box.min[a] = t["centre_lidar"][a].get<double>() - 0.75;
      box.max[a] = t["centre_lidar"][a].get<double>() + 0.75;
    }
    dataset->poses[i].lidar_roi = box;
    const double x = t["centre_camera"][0], y = t["centre_camera"][1], z = t["centre_camera"][2];
    const int u = static_cast<int>(k.fx * x / z + k.cx), v = static_cast<int>(k.fy * y / z + k.cy);
    const int r = static_cast<int>(1.3 * k.fx * o.target.outer_radius / z);
    dataset->poses[i].image_roi = ImageRoi{std::max(0, u - r), std::max(0, v - r), 2 * r, 2 * r};
  }
  ASSERT_TRUE(WriteDatasetManifest(*dataset, dir / "ds/dataset.yaml").ok());
  auto after = pipeline::Session::Open(dir / "ds", {}, {}, nullptr);
  ASSERT_TRUE(after.ok()) << after.message();
  after->Detect();
  for (size_t i = 0; i < after->poses().size(); ++i) {
    const pipeline::PoseState& p = after->poses()[i];
    ASSERT_TRUE(p.Usable()) << p.id << ": " << p.Verdict();
    const auto& t = truth["poses"][i];
    const Eigen::Vector3d lidar(t["centre_lidar"][0], t["centre_lidar"][1], t["centre_lidar"][2]);
    const Eigen::Vector3d camera(t["centre_camera"][0], t["centre_camera"][1],
                                 t["centre_camera"][2]);
    EXPECT_LT((p.lidar.centre - lidar).norm(), 0.01) << p.id;
    EXPECT_LT((p.camera.centre - camera).norm(), 0.01 * camera.norm()) << p.id;
  }
}

}  // namespace
}  // namespace ringcal
