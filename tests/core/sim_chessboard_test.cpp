// The simulator's chessboard board (`ringcal simulate --target chessboard`): its printed squares,
// the poses it draws, and whole simulated datasets calibrated as `ringcal calibrate` does, on a
// 4-layer and a 16-layer lidar. The lidar's plain-board finder on what those datasets showed it:
// a board touching the floor, a board crossed by a few layers only.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/rotation.h"
#include "lidar/beams.h"
#include "lidar/dark_returns.h"
#include "lidar/plain_board.h"
#include "pipeline/session.h"
#include "sim/lidar_presets.h"
#include "sim/pose_sampler.h"
#include "sim/simulator.h"
#include "test_util.h"

namespace ringcal {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(SimulatedChessboard, SquaresAreDarkWhereThePatternSaysAndTheBoardAroundIsWhite) {
  const sim::BoardShape b = sim::SimulationOptions::RecordedChessboard();
  const double s = 0.095, x0 = -3 * s, y0 = -4 * s;  // 6 x 8 squares, the pattern's lower left
  EXPECT_TRUE(b.DarkSquareAt(x0 + 0.5 * s, y0 + 0.5 * s));
  EXPECT_FALSE(b.DarkSquareAt(x0 + 1.5 * s, y0 + 0.5 * s));
  EXPECT_FALSE(b.DarkSquareAt(x0 + 0.5 * s, y0 + 1.5 * s));
  EXPECT_TRUE(b.DarkSquareAt(x0 + 1.5 * s, y0 + 1.5 * s));
  EXPECT_TRUE(b.DarkSquareAt(-x0 - 0.5 * s, -y0 - 0.5 * s));  // 6 + 8 even: the far corner too
  EXPECT_FALSE(b.DarkSquareAt(x0 - 0.01, y0 + 0.5 * s));      // the white margin of the board
  EXPECT_FALSE(b.DarkSquareAt(0.0, -y0 + 0.01));

  // A ray from the lidar onto the board's lower left square and onto its margin.
  sim::Scene scene;
  scene.boards.push_back({sim::PlaceBoard(Eigen::Vector3d(3, 0, 0), 0, 0, 0), b});
  const sim::Board& board = scene.boards[0];
  const Eigen::Vector3d dark = board.T_lidar_board * Eigen::Vector3d(x0 + 0.5 * s, y0 + 0.5 * s, 0);
  const Eigen::Vector3d margin = board.T_lidar_board * Eigen::Vector3d(0.3, 0, 0);
  EXPECT_EQ(sim::CastRay(scene, Eigen::Vector3d::Zero(), dark.normalized()).surface,
            sim::Surface::kSquare);
  EXPECT_EQ(sim::CastRay(scene, Eigen::Vector3d::Zero(), margin.normalized()).surface,
            sim::Surface::kBoard);
}

TEST(SimulatedChessboard, OptionsDescribeAChessboardDatasetAndRefuseTheRingsFaults) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.UseChessboard(sim::SimulationOptions::RecordedChessboard());
  std::string why;
  ASSERT_TRUE(o.Check(&why)) << why;
  const TargetSpec t = sim::DatasetTarget(o.target);
  EXPECT_EQ(t.type, TargetType::kChessboard);
  EXPECT_EQ(t.chessboard.inner_corners[1], 7);
  EXPECT_DOUBLE_EQ(*t.board_height, 0.85);

  sim::SimulationOptions bad = o;
  bad.faults.occluded = 1;
  EXPECT_FALSE(bad.Check(&why));
  bad = o;
  bad.target.chessboard->square = 0;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("target.square"), std::string::npos) << why;
  bad = o;
  bad.target.chessboard->square = 0.2;  // 6 x 0.2 m squares on a 0.61 m board
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("board_width"), std::string::npos) << why;
}

// Every pose: the whole board in the image and above the floor, and every layer of the paper's
// 4-layer fan on it.
TEST(SimulatedChessboard, PosesPutTheBoardInTheImageAndUnderEveryLayer) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.UseChessboard(sim::SimulationOptions::RecordedChessboard());
  o.poses = 12;
  std::mt19937_64 rng(77);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok()) << poses.message();
  double max_roll = 0;
  for (const sim::SampledPose& p : *poses) {
    const sim::Board& b = p.scene.boards[0];
    EXPECT_TRUE(sim::TargetInImage(b, o)) << p.id;
    ASSERT_EQ(p.beams_through_hole.size(), 4u);
    for (int n : p.beams_through_hole) EXPECT_GE(n, o.min_beams_through_hole) << p.id;
    // The board's x axis against the horizontal: how far it is turned in its plane.
    const Eigen::Vector3d x = b.T_lidar_board.rotation() * Eigen::Vector3d::UnitX();
    max_roll = std::max(max_roll, std::abs(std::asin(x.z())) / kDeg);
    for (double sx : {-0.5, 0.5})  // standing on the floor, not in it
      for (double sy : {-0.5, 0.5})
        EXPECT_GE(
            (b.T_lidar_board * Eigen::Vector3d(sx * b.shape.width, sy * b.shape.height, 0)).z(),
            -o.ground_height)
            << p.id;
    const double d = b.T_lidar_board.translation().norm();
    EXPECT_GT(d, o.distance_min - 0.01);
    EXPECT_LT(d, o.distance_max + 0.7);  // the distance is the horizontal one, plus the height
  }
  EXPECT_GT(max_roll, 20.0);  // some poses are turned toward a diamond, as the recording's
}

struct CalibratedRig {
  int used = 0, offered = 0;
  double t_mm = NAN, r_deg = NAN;
  Eigen::Matrix<double, 6, 1> sigma = Eigen::Matrix<double, 6, 1>::Zero();
};

CalibratedRig SimulateAndCalibrate(const std::string& lidar, uint64_t seed, int poses, int scans) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.lidar = *sim::LidarPreset(lidar);
  o.UseChessboard(sim::SimulationOptions::RecordedChessboard());
  o.seed = seed;
  o.poses = poses;
  o.scans_per_pose = scans;
  test::TempDir dir;
  CalibratedRig out;
  auto written = sim::SimulateDataset(o, dir / "ds", {}, {});
  EXPECT_TRUE(written.ok()) << written.message();
  if (!written) return out;
  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(dir / "ds" / "dataset.yaml", {}, {}, &warnings);
  EXPECT_TRUE(session.ok()) << session.message();
  if (!session) return out;
  session->Detect();
  const auto solved = session->Solve();
  EXPECT_TRUE(solved.result.has_value()) << solved.summary.message;
  if (!solved.result) return out;
  out.offered = poses;
  for (const PoseOutcome& p : solved.result->poses) out.used += p.used;
  out.t_mm = 1000 * TranslationDistance(solved.result->T_camera_lidar, o.T_camera_lidar);
  out.r_deg = RotationDistance(solved.result->T_camera_lidar, o.T_camera_lidar) / kDeg;
  if (solved.result->covariance) out.sigma = solved.result->covariance->diagonal().cwiseSqrt();
  return out;
}

// Seeds the benchmark (bench/sim_chessboard.cpp, seeds 1 to 20) does not use, and its scans: 10
// a pose on the 4-layer lidar, 1 on the 16-layer one. Bounds a few times
// its medians: the test checks the whole path works, the benchmark how well.
TEST(SimulatedChessboard, CalibratesOnTheFourLayerLidar) {
  const CalibratedRig r = SimulateAndCalibrate("paper", 101, 8, 10);
  EXPECT_GE(r.used, 7);
  EXPECT_LT(r.t_mm, 15.0);
  EXPECT_LT(r.r_deg, 0.3);
  for (int k = 0; k < 3; ++k) EXPECT_GT(r.sigma(k), 0.002 * kDeg) << k;  // not a zero sigma
  for (int k = 3; k < 6; ++k) EXPECT_GT(r.sigma(k), 1e-5) << k;
  EXPECT_LT(r.sigma.tail<3>().norm(), 0.02);
}

TEST(SimulatedChessboard, CalibratesOnASixteenLayerSweep) {
  const CalibratedRig r = SimulateAndCalibrate("vlp16", 102, 8, 1);
  EXPECT_GE(r.used, 7);
  EXPECT_LT(r.t_mm, 10.0);
  EXPECT_LT(r.r_deg, 0.25);
  for (int k = 3; k < 6; ++k) EXPECT_GT(r.sigma(k), 1e-5) << k;
  EXPECT_LT(r.sigma.tail<3>().norm(), 0.01);
}

// Beams of a scan of `scene` as the pipeline hands them to the plain-board finder.
std::vector<lidar::Beam> Beams(const sim::Scene& scene, const sim::LidarModel& lidar) {
  std::mt19937_64 rng(5);
  return lidar::ToBeams(sim::SimulateScan(scene, lidar, rng), 0);
}

// Standing on the floor the board is one object with it along the lowest layers: the floor is
// that object's largest flat part, the board its second.
TEST(PlainBoardFinder, FindsABoardTouchingTheFloor) {
  sim::Scene scene;
  const sim::BoardShape b = sim::SimulationOptions::RecordedChessboard();
  scene.ground_height = 0.5;
  const double lift = -0.5 + 0.5 * b.height + 0.01;  // the board's foot 1 cm over the floor
  scene.boards.push_back({sim::PlaceBoard(Eigen::Vector3d(2.5, 0.3, lift), 0.3, 0, 0), b});
  const sim::LidarModel vlp16 = *sim::LidarPreset("vlp16");
  const auto found = lidar::FindPlainBoards(Beams(scene, vlp16), 1, sim::DatasetTarget(b));
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(found[0].usable) << found[0].verdict;
  const Eigen::Vector3d n = scene.boards[0].T_lidar_board.rotation() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::abs(found[0].plane.normal.dot(n)), std::cos(2 * kDeg));
}

// Four layers 0.8 deg apart see a band 11 cm high of a 0.61 x 0.85 m board at 2.7 m: the board
// is found, and its normal says how loose its tilt is (the band's height against its width).
TEST(PlainBoardFinder, AFewLayersSeeABandWhoseNormalIsLooser) {
  const sim::BoardShape b = sim::SimulationOptions::RecordedChessboard();
  sim::Scene scene;
  scene.boards.push_back({sim::PlaceBoard(Eigen::Vector3d(2.7, 0.2, 0), 0.2, 0, 40 * kDeg), b});
  const sim::LidarModel paper = *sim::LidarPreset("paper");
  const auto band = lidar::FindPlainBoards(Beams(scene, paper), 1, sim::DatasetTarget(b));
  ASSERT_FALSE(band.empty());
  EXPECT_TRUE(band[0].usable) << band[0].verdict;
  EXPECT_EQ(band[0].layers_on_board, 4);
  const sim::LidarModel vlp16 = *sim::LidarPreset("vlp16");
  const auto whole = lidar::FindPlainBoards(Beams(scene, vlp16), 1, sim::DatasetTarget(b));
  ASSERT_FALSE(whole.empty());
  ASSERT_TRUE(whole[0].usable) << whole[0].verdict;
  // 2 cm noise over 11 cm of height: about a degree; over the whole board a small fraction.
  EXPECT_GT(band[0].normal_sigma, 0.3 * kDeg);
  EXPECT_LT(band[0].normal_sigma, 5 * kDeg);
  EXPECT_LT(whole[0].normal_sigma, 0.5 * band[0].normal_sigma);
  EXPECT_GT(whole[0].normal_sigma, 0.01 * kDeg);
}

// The recording's board returns: black squares at an intensity of 1 to 5, white board at 30 to
// 100. The bright ones are told apart; a board of one brightness, or no intensities, keeps all.
TEST(DarkReturns, BrightReturnsAreTheUpperOfTwoClassesOfIntensity) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> dark(1, 5), bright(30, 100), plain(40, 60);
  std::vector<float> board;
  for (int i = 0; i < 300; ++i) board.push_back(i % 5 < 2 ? dark(rng) : bright(rng));
  const std::vector<size_t> kept = lidar::BrightReturns(board);
  EXPECT_EQ(kept.size(), 180u);
  for (size_t i : kept) EXPECT_GE(board[i], 30.f) << i;

  std::vector<float> one;
  for (int i = 0; i < 300; ++i) one.push_back(plain(rng));
  EXPECT_EQ(lidar::BrightReturns(one).size(), one.size());
  board[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(lidar::BrightReturns(board).size(), board.size());
  std::vector<float> mostly_dark(300, 2.f);
  for (int i = 0; i < 20; ++i) mostly_dark[static_cast<size_t>(i)] = 80.f;  // 93 % dark: no print
  EXPECT_EQ(lidar::BrightReturns(mostly_dark).size(), mostly_dark.size());
}

// The VLP-16 as the real recording shows it: its black-square returns read 12 mm long, and its
// 5.5 mrad spot returns from the board up to its radius (5.5 mm at 2 m) beyond the board's edge.
TEST(SimulatedChessboard, TheVlp16ReadsDarkSquaresLongAndSeesTheBoardLarger) {
  sim::LidarModel vlp16 = *sim::LidarPreset("vlp16");
  vlp16.range_noise = 0;
  vlp16.dropout = vlp16.dark_dropout = 0;
  sim::Scene scene;
  const sim::BoardShape b = sim::SimulationOptions::RecordedChessboard();
  scene.boards.push_back({sim::PlaceBoard(Eigen::Vector3d(2.0, 0, 0), 0, 0, 0), b});
  std::mt19937_64 rng(2);
  const Scan scan = sim::SimulateScan(scene, vlp16, rng);
  const Rigid3 T_board_lidar = scene.boards[0].T_lidar_board.Inverse();
  double dark_depth = 0, bright_depth = 0, widest = 0;
  int dark = 0, bright = 0;
  for (const ScanPoint& p : scan.points) {
    const Eigen::Vector3d q = T_board_lidar * Eigen::Vector3d(p.x, p.y, p.z);
    if (std::abs(q.z()) > 0.1) continue;  // not the board
    widest = std::max(widest, std::abs(q.x()));
    (p.intensity < 20 ? dark_depth : bright_depth) += -q.z();
    ++(p.intensity < 20 ? dark : bright);
  }
  ASSERT_GT(dark, 50);
  ASSERT_GT(bright, 50);
  // Behind the board's plane along the beams, which here nearly face it.
  EXPECT_NEAR(dark_depth / dark - bright_depth / bright, 0.012, 0.002);
  // The board's side edges at x = +-0.305 m: returns up to the spot's radius beyond them.
  EXPECT_GT(widest, 0.305 + 0.002);
  EXPECT_LT(widest, 0.305 + 0.0055);
}

}  // namespace
}  // namespace ringcal
