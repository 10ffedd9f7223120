// The intrinsics refitted on a chessboard's corners and the test of a camera file against them
// (camera/corner_calibration.h), on corners projected through a known fisheye with pixel noise.
#include <gtest/gtest.h>

#include <random>

#include "camera/corner_calibration.h"
#include "camera/projection.h"
#include "geometry/rotation.h"
#include "sim/simulation_options.h"

namespace ringcal {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kNoisePx = 0.15;  // the real recording's corners: 0.14 px RMS refitted

TargetSpec Board() {  // the real recording's
  return sim::DatasetTarget(sim::SimulationOptions::RecordedChessboard());
}

// The simulator's fisheye: 1280 x 800, the real recording's k1..k4.
Intrinsics Fisheye() {
  return sim::SimulationOptions::FisheyeCamera();
}

// `count` boards 2-5 m ahead, turned, tilted and spread over the image, their corners through k
// with Gaussian pixel noise of noise_px.
std::vector<std::vector<Eigen::Vector2d>> Views(const Intrinsics& k, int count, unsigned seed,
                                                double noise_px = kNoisePx) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> noise(0, noise_px);
  const std::vector<Eigen::Vector3d> board = ChessboardCornersOnBoard(Board());
  std::vector<std::vector<Eigen::Vector2d>> views;
  while (static_cast<int>(views.size()) < count) {
    const double z = 3.5 + 1.5 * u(rng);
    const Eigen::Vector3d t(0.55 * z * u(rng), 0.35 * z * u(rng), z);
    const Eigen::Matrix3d R = MatrixFromRotationVector(
        Eigen::Vector3d(35 * kDeg * u(rng), 35 * kDeg * u(rng), 45 * kDeg + 20 * kDeg * u(rng)));
    std::vector<Eigen::Vector3d> in_camera;
    for (const Eigen::Vector3d& p : board) in_camera.push_back(R * p + t);
    std::vector<Eigen::Vector2d> pixels = ProjectPoints(k, in_camera);
    bool inside = true;
    for (Eigen::Vector2d& p : pixels) {
      inside = inside && p.x() > 0 && p.y() > 0 && p.x() < k.image_width && p.y() < k.image_height;
      p += Eigen::Vector2d(noise(rng), noise(rng));
    }
    if (inside) views.push_back(pixels);
  }
  return views;
}

TEST(CornerCalibration, TheCamerasOwnFileIsNotRejected) {
  // Over 20 datasets the statistic of the true intrinsics averages about 1 (its F distribution's
  // mean); at a 1e-3 level none of them is rejected.
  double sum = 0;
  int rejected = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const CornerRefit r = RefitOnCorners(Views(Fisheye(), 20, seed), Board(), Fisheye());
    ASSERT_TRUE(r.usable) << r.verdict;
    EXPECT_EQ(r.parameters, 8);
    EXPECT_EQ(r.residuals, 20 * 35 * 2);
    EXPECT_GE(r.rss_start, r.rss_refit);
    sum += r.statistic;
    rejected += r.StartRejected();
  }
  EXPECT_EQ(rejected, 0);
  EXPECT_GT(sum / 20, 0.4);
  EXPECT_LT(sum / 20, 2.0);
}

TEST(CornerCalibration, AFileOffByAFewPixelsIsRejectedAndTheRefitIsTheCameras) {
  Intrinsics file = Fisheye();
  file.fx *= 1.004;  // 0.4 % and 9 px: the real recording's file against its corners
  file.fy *= 1.004;
  file.cy += 9;
  const CornerRefit r = RefitOnCorners(Views(Fisheye(), 20, 7), Board(), file);
  ASSERT_TRUE(r.usable) << r.verdict;
  EXPECT_TRUE(r.StartRejected()) << r.statistic << " against " << r.limit;
  const Intrinsics truth = Fisheye();
  const double sigma_fx = std::sqrt(r.covariance(0, 0)), sigma_cy = std::sqrt(r.covariance(3, 3));
  EXPECT_LT(std::abs(r.intrinsics.fx - truth.fx), 4 * sigma_fx);
  EXPECT_LT(std::abs(r.intrinsics.cy - truth.cy), 4 * sigma_cy);
  EXPECT_LT(std::abs(r.intrinsics.cy - truth.cy), 3.0);  // px, a third of the file's error
}

TEST(CornerCalibration, OneSigmaMatchesTheSpreadOverTrials) {
  // The refit's 1-sigma of fx, fy, cx, cy against the spread of its error over 40 trials of the
  // same boards with fresh noise: within 0.6-1.6 (40 trials give the spread to about 11 %).
  const Intrinsics truth = Fisheye();
  const std::vector<std::vector<Eigen::Vector2d>> clean = Views(truth, 12, 3, 0.0);
  Eigen::Vector4d sum_sq = Eigen::Vector4d::Zero(), sum_sigma2 = Eigen::Vector4d::Zero();
  constexpr int kTrials = 40;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, kNoisePx);
  for (int trial = 0; trial < kTrials; ++trial) {
    auto views = clean;
    for (auto& v : views)
      for (Eigen::Vector2d& p : v) p += Eigen::Vector2d(noise(rng), noise(rng));
    const CornerRefit r = RefitOnCorners(views, Board(), truth);
    ASSERT_TRUE(r.usable) << r.verdict;
    const Eigen::Vector4d error(r.intrinsics.fx - truth.fx, r.intrinsics.fy - truth.fy,
                                r.intrinsics.cx - truth.cx, r.intrinsics.cy - truth.cy);
    sum_sq += error.cwiseProduct(error);
    sum_sigma2 += r.covariance.diagonal().head<4>();
  }
  for (int j = 0; j < 4; ++j) {
    const double ratio = std::sqrt(sum_sq(j) / sum_sigma2(j));
    EXPECT_GT(ratio, 0.6) << "parameter " << j;
    EXPECT_LT(ratio, 1.6) << "parameter " << j;
  }
}

TEST(CornerCalibration, TooFewViewsOrTermsItCannotRefitAreSaid) {
  const CornerRefit few = RefitOnCorners(Views(Fisheye(), 3, 1), Board(), Fisheye());
  EXPECT_FALSE(few.usable);
  EXPECT_FALSE(few.StartRejected());
  Intrinsics rational = Fisheye();
  rational.lens = LensModel::kPinhole;
  rational.distortion = {0, 0, 0, 0, 0, 0, 0, 0};
  const CornerRefit eight = RefitOnCorners(Views(rational, 6, 1), Board(), rational);
  EXPECT_FALSE(eight.usable);
}

}  // namespace
}  // namespace ringcal
