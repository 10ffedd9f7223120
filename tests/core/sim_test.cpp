// The simulator against its own ground truth: the written images, scans and truth files agree
// with the geometry they were made from.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/projection.h"
#include "common/status.h"
#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "sim/contours.h"
#include "sim/pose_sampler.h"
#include "sim/simulator.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Eigen::Vector3d Vec3(const json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Eigen::Matrix4d Mat4(const json& j) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = j[r][c].get<double>();
  return m;
}

json ReadJson(const fs::path& p) {
  return json::parse(test::ReadText(p));
}

sim::SimulationOptions SmallOptions(uint64_t seed) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.seed = seed;
  o.poses = 4;
  o.scans_per_pose = 2;
  return o;
}

// Bilinear sample of a grey image.
double Sample(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xx, int yy) {
    xx = std::clamp(xx, 0, img.cols - 1);
    yy = std::clamp(yy, 0, img.rows - 1);
    return static_cast<double>(img.at<uint8_t>(yy, xx));
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// Signed offset (pixels, along `normal`) of the strongest intensity gradient within +-3 px of q.
double EdgeOffset(const cv::Mat& img, const Eigen::Vector2d& q, const Eigen::Vector2d& normal) {
  constexpr double kStep = 0.05;
  double best = 0, best_t = 0;
  std::vector<double> g;
  for (double t = -3; t <= 3 + 1e-9; t += kStep) {
    const Eigen::Vector2d a = q + (t - 0.5) * normal, b = q + (t + 0.5) * normal;
    const double grad = std::abs(Sample(img, b.x(), b.y()) - Sample(img, a.x(), a.y()));
    if (grad > best) {
      best = grad;
      best_t = t;
    }
  }
  return best_t;
}

struct EdgeFit {
  double mean_abs = 0;     // mean |offset|, pixels
  double mean_signed = 0;  // mean offset along the outward normal: a bias of the rendering
};

// Offsets between the projected true circle of `radius` and the strongest image gradient.
EdgeFit MeasureEdges(const cv::Mat& img, const Rigid3& T_camera_board, const Intrinsics& k,
                     double radius) {
  EdgeFit fit;
  const int n = 120;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, da = 1e-4;
    auto at = [&](double angle) {
      return ProjectPoint(k, T_camera_board * Eigen::Vector3d(radius * std::cos(angle),
                                                              radius * std::sin(angle), 0));
    };
    const Eigen::Vector2d q = at(a);
    const Eigen::Vector2d tangent = (at(a + da) - at(a - da)).normalized();
    const double offset = EdgeOffset(img, q, Eigen::Vector2d(-tangent.y(), tangent.x()));
    fit.mean_abs += std::abs(offset) / n;
    fit.mean_signed += offset / n;
  }
  return fit;
}

// Every pose's image: the true outer and inner circles, projected, lie on the strongest gradient
// (mean |offset| <= 0.3 px) with no bias (mean signed offset <= 0.05 px).
void ExpectImagesOnTheTrueCircles(const fs::path& dataset, const json& truth,
                                  const sim::SimulationOptions& o) {
  for (const json& p : truth["poses"]) {
    auto image = ReadImage(dataset / p["id"].get<std::string>() / "image.png");
    ASSERT_TRUE(image.ok());
    const Rigid3 T_camera_board = o.T_camera_lidar * *Rigid3::FromMatrix(Mat4(p["T_lidar_board"]));
    for (double r : {o.target.outer_radius, o.target.inner_radius}) {
      const EdgeFit fit = MeasureEdges(*image, T_camera_board, o.camera, r);
      EXPECT_LE(fit.mean_abs, 0.3) << p["id"] << " radius " << r;
      EXPECT_LE(std::abs(fit.mean_signed), 0.05) << p["id"] << " radius " << r;
    }
  }
}

class Simulated : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    auto s = sim::SimulateDataset(SmallOptions(11), dir_->path() / "ds");
    ASSERT_TRUE(s.ok()) << s.message();
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path Dir() { return dir_->path() / "ds"; }
  static test::TempDir* dir_;
};
test::TempDir* Simulated::dir_ = nullptr;

TEST_F(Simulated, WritesAReadableDatasetInTheContractFormat) {
  std::vector<std::string> warnings;
  auto d = ReadDatasetManifest(Dir(), &warnings);
  ASSERT_TRUE(d.ok()) << d.message();
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(d->poses.size(), 4u);
  for (const PoseEntry& p : d->poses) {
    ASSERT_EQ(p.scans.size(), 2u);
    auto scan = ReadScan(d->Resolve(p.scans[0]));
    ASSERT_TRUE(scan.ok()) << scan.message();
    EXPECT_TRUE(scan->has_layer);
    EXPECT_GT(scan->points.size(), 500u);
    auto image = ReadImage(d->Resolve(p.image));
    ASSERT_TRUE(image.ok()) << image.message();
    EXPECT_EQ(image->cols, 640);
  }
  auto gt = ReadResult(Dir() / "ground_truth.json");
  ASSERT_TRUE(gt.ok()) << gt.message();
  EXPECT_EQ(gt->poses.size(), 4u);
}

TEST_F(Simulated, IntrinsicsFileReadsWithCvFileStorage) {
  cv::FileStorage fs((Dir() / "camera.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat k;
  fs["camera_matrix"] >> k;
  const Intrinsics truth = sim::SimulationOptions::Default().camera;
  EXPECT_EQ(k.at<double>(0, 0), truth.fx);
  EXPECT_EQ(k.at<double>(1, 1), truth.fy);
  EXPECT_EQ(k.at<double>(0, 2), truth.cx);
}

TEST_F(Simulated, TrueTransformMapsLidarCentresAndNormalsOntoCameraOnes) {
  auto gt = ReadResult(Dir() / "ground_truth.json");
  ASSERT_TRUE(gt.ok()) << gt.message();
  const json truth = ReadJson(Dir() / "truth_poses.json");
  ASSERT_EQ(truth["poses"].size(), 4u);
  for (const json& p : truth["poses"]) {
    const Eigen::Vector3d c_l = Vec3(p["centre_lidar"]), c_c = Vec3(p["centre_camera"]);
    const Eigen::Vector3d n_l = Vec3(p["normal_lidar"]), n_c = Vec3(p["normal_camera"]);
    EXPECT_LT((gt->T_camera_lidar * c_l - c_c).norm(), 1e-9);
    EXPECT_LT((gt->T_camera_lidar.rotation() * n_l - n_c).norm(), 1e-9);
    EXPECT_NEAR(n_l.norm(), 1.0, 1e-12);
    // The board faces both sensors.
    EXPECT_LT(n_l.dot(c_l), 0.0);
    EXPECT_LT(n_c.dot(c_c), 0.0);
  }
}

TEST_F(Simulated, ProjectedTrueCirclesLieOnTheRenderedRingEdges) {
  const json truth = ReadJson(Dir() / "truth_poses.json");
  const sim::SimulationOptions o = SmallOptions(11);
  ExpectImagesOnTheTrueCircles(Dir(), truth, o);
}

TEST(Simulator, RingEdgesMatchWithLensDistortionToo) {
  test::TempDir dir;
  sim::SimulationOptions o = SmallOptions(5);
  o.poses = 2;
  o.scans_per_pose = 1;
  o.camera.distortion = {-0.25, 0.05, 0, 0, 0};
  auto s = sim::SimulateDataset(o, dir / "ds");
  ASSERT_TRUE(s.ok()) << s.message();
  const json truth = ReadJson(dir / "ds/truth_poses.json");
  auto k = ReadIntrinsics(dir / "ds/camera.yaml");
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->distortion, o.camera.distortion);
  ExpectImagesOnTheTrueCircles(dir / "ds", truth, o);
}

// Points of a layer next to the hole gap: board points whose azimuth neighbour went through.
TEST(Simulator, LidarPointsBesideEachHoleGapLieWithinNoiseOfTheTrueBorder) {
  for (double noise : {0.0, 0.02}) {
    test::TempDir dir;
    sim::SimulationOptions o = SmallOptions(3);
    o.lidar.range_noise = noise;
    auto s = sim::SimulateDataset(o, dir / "ds");
    ASSERT_TRUE(s.ok()) << s.message();
    const json truth = ReadJson(dir / "ds/truth_poses.json");
    int gaps = 0;
    for (const json& p : truth["poses"]) {
      const Rigid3 T_lidar_board = *Rigid3::FromMatrix(Mat4(p["T_lidar_board"]));
      const Rigid3 T_board_lidar = T_lidar_board.Inverse();
      const double range = T_lidar_board.translation().norm();
      auto scan = ReadScan(dir / "ds" / p["id"].get<std::string>() / "scan_000.pcd");
      ASSERT_TRUE(scan.ok());
      // Azimuth order within each layer is the order of the file.
      for (int layer = 0; layer < o.lidar.layers; ++layer) {
        std::vector<Eigen::Vector3d> pts;
        for (const ScanPoint& q : scan->points)
          if (q.layer == layer) pts.emplace_back(q.x, q.y, q.z);
        auto on_board = [&](const Eigen::Vector3d& q) {
          const Eigen::Vector3d b = T_board_lidar * q;
          return std::abs(b.z()) < 4 * noise + 0.02 && std::abs(b.x()) < 0.5 &&
                 std::abs(b.y()) < 0.5;
        };
        for (size_t i = 0; i + 1 < pts.size(); ++i) {
          const bool a = on_board(pts[i]), b = on_board(pts[i + 1]);
          if (a == b) continue;
          const Eigen::Vector3d border = T_board_lidar * (a ? pts[i] : pts[i + 1]);
          if (std::hypot(border.x(), border.y()) > 0.4) continue;  // the board's outer edge
          ++gaps;
          // Distance from the true border circle, in 3D.
          const double rho = std::hypot(border.x(), border.y());
          const double dist = std::hypot(rho - o.target.inner_radius, border.z());
          const double step =
              range * o.lidar.azimuth_step_deg * M_PI / 180 / std::cos(o.yaw_max_deg * M_PI / 180);
          EXPECT_LE(dist, step + 4 * noise + 1e-4) << p["id"] << " layer " << layer;
          EXPECT_GE(rho, o.target.inner_radius - 4 * noise - 1e-4);
        }
      }
    }
    EXPECT_GE(gaps, 2 * 4 * 4) << "every layer of every pose crosses the hole twice";
  }
}

TEST(Simulator, SameSeedGivesTheSameBytesAndAnotherSeedDoesNot) {
  test::TempDir dir;
  for (const char* name : {"a", "b"})
    ASSERT_TRUE(sim::SimulateDataset(SmallOptions(42), dir / name).ok());
  ASSERT_TRUE(sim::SimulateDataset(SmallOptions(43), dir / "c").ok());
  int files = 0, same_as_c = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "a")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), dir / "a");
    EXPECT_EQ(test::ReadText(e.path()), test::ReadText(dir / "b" / rel)) << rel;
    if (fs::exists(dir / "c" / rel) && test::ReadText(e.path()) == test::ReadText(dir / "c" / rel))
      ++same_as_c;
    ++files;
  }
  EXPECT_EQ(files, 4 + 4 * 3);  // manifest, camera, truth, ground truth + per pose image, 2 scans
  EXPECT_LE(same_as_c, 2);      // only camera.yaml and dataset.yaml do not depend on the seed
}

// A board placed as told comes after the random poses, which stay byte for byte; one the camera
// cannot see whole fails the run, naming it.
TEST(Simulator, PlacedBoardsFollowTheRandomPosesWhichStayTheSame) {
  test::TempDir dir;
  sim::SimulationOptions o = SmallOptions(42);
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "a").ok());
  const Eigen::Vector3d centre(4.0, 0.3, 0.0);
  o.placed_boards = {sim::PlaceBoard(centre, 0.2, 0.1, 0)};
  auto placed = sim::SimulateDataset(o, dir / "b");
  ASSERT_TRUE(placed.ok()) << placed.message();
  EXPECT_EQ(placed->poses, o.poses + 1);
  for (const auto& e : fs::recursive_directory_iterator(dir / "a")) {
    const fs::path rel = fs::relative(e.path(), dir / "a");
    if (e.is_regular_file() && rel.string().rfind("p0", 0) == 0) {  // the poses' files
      EXPECT_EQ(test::ReadText(e.path()), test::ReadText(dir / "b" / rel)) << rel;
    }
  }
  const auto truth = nlohmann::json::parse(test::ReadText(placed->truth_poses));
  bool found = false;
  for (const auto& p : truth["poses"]) {
    if (p["id"] != "p05") continue;
    found = true;
    const auto& c = p["centre_lidar"];
    EXPECT_NEAR(c[0].get<double>(), centre.x(), 1e-9);
    EXPECT_NEAR(c[1].get<double>(), centre.y(), 1e-9);
  }
  EXPECT_TRUE(found) << truth.dump();
  o.placed_boards = {sim::PlaceBoard(Eigen::Vector3d(0, 6, 0), 0, 0, 0)};  // beside the camera
  auto unseen = sim::SimulateDataset(o, dir / "c");
  ASSERT_FALSE(unseen.ok());
  EXPECT_EQ(unseen.code(), StatusCode::kInconsistent) << unseen.message();
  EXPECT_NE(unseen.message().find("placed board p05"), std::string::npos) << unseen.message();
}

// A few-layers fault is the lidar's alone: the board stands on the ground, not in it, and the
// camera sees the whole ring; one layer crosses the hole and no beam of another touches it (a
// layer grazing its edge is one the detector may count).
TEST(Simulator, AFewLayersFaultHidesNothingFromTheCameraAndLetsOneLayerThrough) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 6;
  o.faults.few_layers = 3;
  int faulty = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    std::mt19937_64 rng(seed);
    auto poses = sim::SamplePoses(o, rng);
    ASSERT_TRUE(poses.ok()) << poses.message();
    for (const sim::SampledPose& pose : *poses) {
      if (!pose.faults.few_layers) continue;
      ++faulty;
      const sim::Board& board = pose.scene.boards[0];
      for (double sx : {-0.5, 0.5})
        for (double sy : {-0.5, 0.5})
          EXPECT_GE((board.T_lidar_board *
                     Eigen::Vector3d(sx * board.shape.width, sy * board.shape.height, 0))
                        .z(),
                    -o.ground_height)
              << "seed " << seed << " " << pose.id;
      EXPECT_TRUE(sim::TargetInImage(board, o)) << "seed " << seed << " " << pose.id;
      int touched = 0;
      for (int n : pose.beams_through_hole) touched += n > 0;
      EXPECT_EQ(touched, 1) << "seed " << seed << " " << pose.id;
    }
  }
  EXPECT_EQ(faulty, 8 * 3);
}

TEST(Simulator, InjectsTheRequestedFaults) {
  test::TempDir dir;
  sim::SimulationOptions o = SmallOptions(8);
  o.poses = 8;
  o.scans_per_pose = 1;
  o.faults.mismatched_pairs = 1;
  o.faults.occluded = 1;
  o.faults.second_board = 1;
  o.faults.few_layers = 1;
  auto s = sim::SimulateDataset(o, dir / "ds");
  ASSERT_TRUE(s.ok()) << s.message();
  const json truth = ReadJson(dir / "ds/truth_poses.json");
  int swapped = 0, occluded = 0, second = 0, few = 0;
  for (const json& p : truth["poses"]) {
    if (p["image_of"] != p["id"]) ++swapped;
    const std::string fault = p["fault"];
    if (fault.find("occluded") != std::string::npos) ++occluded;
    if (p.contains("T_lidar_distractors")) ++second;
    int crossing = 0;
    for (const json& n : p["beams_through_hole"]) crossing += n.get<int>() >= 3;
    if (crossing <= 2) ++few;
  }
  EXPECT_EQ(swapped, 2);
  EXPECT_EQ(occluded, 1);
  EXPECT_EQ(second, 1);
  EXPECT_EQ(few, 1);
  auto gt = ReadResult(dir / "ds/ground_truth.json");
  ASSERT_TRUE(gt.ok());
  int unused = 0;
  for (const PoseOutcome& p : gt->poses) unused += !p.used;
  EXPECT_EQ(unused, 4);  // the mismatched pair, the occluded and the few-layers pose
}

TEST(Simulator, RefusesToOverwriteAFolderAndBadOptions) {
  test::TempDir dir;
  test::WriteText(dir / "ds/keep.txt", "precious");
  auto s = sim::SimulateDataset(SmallOptions(1), dir / "ds");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kWouldOverwrite) << s.message();
  EXPECT_EQ(test::ReadText(dir / "ds/keep.txt"), "precious");
  sim::SimulationOptions bad = SmallOptions(1);
  bad.faults.mismatched_pairs = 3;
  EXPECT_FALSE(sim::SimulateDataset(bad, dir / "other").ok());
  EXPECT_FALSE(fs::exists(dir / "other"));
  // Counts whose int sum wraps negative (as `--fault occluded=2000000000` twice made it) are
  // refused, not taken as fewer faults than poses.
  bad = SmallOptions(1);
  bad.faults.occluded = bad.faults.second_board = 2000000000;
  std::string why;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_EQ(bad.faults.Total(), 4000000000LL);
  EXPECT_FALSE(sim::SimulateDataset(bad, dir / "other").ok());
  EXPECT_FALSE(fs::exists(dir / "other"));
}

TEST(Simulator, ContourModeGivesProjectedRingContoursWithTheRequestedNoise) {
  sim::SimulationOptions o = SmallOptions(6);
  std::mt19937_64 rng(6);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  const sim::Board& board = (*poses)[0].scene.boards[0];
  const Rigid3 T_camera_board = o.T_camera_lidar * board.T_lidar_board;
  for (double sigma : {0.0, 2.0}) {
    const auto pts = sim::RingContour(board, o.T_camera_lidar, o.camera, 0.33, 400, sigma, rng);
    ASSERT_EQ(pts.size(), 400u);
    // Distance of each point to the exactly projected circle, through a fine sampling of it.
    double sum2 = 0;
    for (const Eigen::Vector2d& q : pts) {
      double best = INFINITY;
      for (int k = 0; k < 3600; ++k) {
        const double a = 2 * M_PI * k / 3600;
        const Eigen::Vector2d c = ProjectPoint(
            o.camera, T_camera_board * Eigen::Vector3d(0.33 * std::cos(a), 0.33 * std::sin(a), 0));
        best = std::min(best, (c - q).norm());
      }
      sum2 += best * best;
    }
    const double rms = std::sqrt(sum2 / pts.size());
    // Only the noise across the curve shows: one of the two coordinates' worth.
    if (sigma == 0)
      EXPECT_LT(rms, 0.05);
    else
      EXPECT_NEAR(rms, sigma, 0.25 * sigma);
  }
  const Intrinsics k = sim::PerturbIntrinsics(o.camera, 0.01, 2.0, rng);
  EXPECT_NE(k.fx, o.camera.fx);
  EXPECT_NEAR(k.fx / o.camera.fx, 1.0, 0.05);
  EXPECT_NEAR(k.cx, o.camera.cx, 10.0);
}

TEST(Simulator, PixelNoiseWritesTheContourFile) {
  test::TempDir dir;
  sim::SimulationOptions o = SmallOptions(2);
  o.scans_per_pose = 1;
  o.contour_noise_px = 1.5;
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "ds").ok());
  const json c = ReadJson(dir / "ds/contours.json");
  EXPECT_EQ(c["format"], "ringcal-contours/1");
  EXPECT_EQ(c["sigma_px"].get<double>(), 1.5);
  ASSERT_EQ(c["poses"].size(), 4u);
  EXPECT_EQ(c["poses"][0]["outer"].size(), 180u);
  EXPECT_EQ(c["poses"][0]["inner"].size(), 180u);
}

TEST(Simulator, PaperPresetHasThePapersRig) {
  const sim::SimulationOptions o = sim::SimulationOptions::Paper();
  EXPECT_EQ(o.poses, 7);
  EXPECT_EQ(o.scans_per_pose, 20);
  EXPECT_LT((o.T_camera_lidar.translation() - Eigen::Vector3d(-0.2, 0.8, 1.8)).norm(), 1e-15);
  // The lidar's forward axis seen from the camera: pitched up by alpha = 11 deg (camera looks
  // down), turned by beta = -1 deg.
  const Eigen::Vector3d fwd = o.T_camera_lidar.rotation() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::asin(-fwd.y()) * 180 / M_PI, 11.0, 0.05);
}

}  // namespace
}  // namespace ringcal
