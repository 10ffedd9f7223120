// The consistency gate, the covariance-weighted solve and its covariance, on synthetic circle
// pairs whose noise is drawn from the covariances they carry.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "extrinsic/calibrate.h"
#include "extrinsic/consistency.h"
#include "geometry/rotation.h"
#include "sim/simulation_options.h"

namespace ringcal::extrinsic {
namespace {

constexpr double kDeg = M_PI / 180.0;
const Rigid3 kTruth = sim::SimulationOptions::Paper().T_camera_lidar;

// A ring's camera centre is uncertain mostly along its ray (depth from the ring's apparent size);
// the lidar's about equally each way; both normals by about a degree.
constexpr double kCameraLateral = 0.002, kCameraDepthPerMetre = 0.002, kLidarCentre = 0.004;
constexpr double kNormalSigma = 0.8 * kDeg;

Eigen::Matrix3d RayCovariance(const Eigen::Vector3d& c) {
  const Eigen::Vector3d ray = c.normalized();
  const double depth = kCameraDepthPerMetre * c.norm();
  return kCameraLateral * kCameraLateral * (Eigen::Matrix3d::Identity() - ray * ray.transpose()) +
         depth * depth * ray * ray.transpose();
}

Eigen::Matrix3d AcrossCovariance(const Eigen::Vector3d& n) {
  return kNormalSigma * kNormalSigma * (Eigen::Matrix3d::Identity() - n * n.transpose());
}

Eigen::Vector3d Draw(const Eigen::Matrix3d& cov, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d e;
  for (int i = 0; i < 3; ++i) e(i) = std::sqrt(std::max(0.0, eig.eigenvalues()(i))) * g(rng);
  return eig.eigenvectors() * e;
}

// n poses 3-8 m ahead with their covariances; `mismatched` of them (the last) take the camera
// circle of a target elsewhere, as an image of another pose would.
std::vector<PosePair> MakePoses(int n, int mismatched, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<PosePair> poses;
  for (int i = 0; i < n; ++i) {
    auto place = [&] {
      const double d = 5.5 + 2.5 * u(rng), az = 0.6 * u(rng);
      const Eigen::Vector3d c(d * std::cos(az), d * std::sin(az), 0.8 * u(rng));
      const Eigen::Vector3d normal =
          (RotationZ(30 * kDeg * u(rng)) * RotationY(15 * kDeg * u(rng)) * -c.normalized())
              .normalized();
      return std::make_pair(c, normal);
    };
    const auto [c, normal] = place();
    auto [cc, cn] = std::make_pair(c, normal);
    if (i >= n - mismatched) std::tie(cc, cn) = place();
    const Eigen::Vector3d camera_c = kTruth * cc, camera_n = kTruth.rotation() * cn;
    Feature lidar = Feature::Circle("hole", {c, normal, 0.23});
    lidar.centre_covariance = kLidarCentre * kLidarCentre * Eigen::Matrix3d::Identity();
    lidar.normal_covariance = AcrossCovariance(normal);
    Feature camera = Feature::Circle("hole", {camera_c, camera_n, 0.23});
    camera.centre_covariance = RayCovariance(camera_c);
    camera.normal_covariance = AcrossCovariance(camera_n);
    lidar.centre += Draw(lidar.centre_covariance, rng);
    lidar.normal = (lidar.normal + Draw(lidar.normal_covariance, rng)).normalized();
    camera.centre += Draw(camera.centre_covariance, rng);
    camera.normal = (camera.normal + Draw(camera.normal_covariance, rng)).normalized();
    poses.push_back({"p" + std::to_string(i + 1), {{lidar, camera}}});
  }
  return poses;
}

// The chi-square of consistent poses under their weighted solve averages its degrees of freedom:
// the gate's scale is right, neither too strict (it would refuse good sets) nor too loose.
TEST(Consistency, ConsistentPosesGiveAChiSquareOfTheirDegreesOfFreedom) {
  std::mt19937_64 rng(7);
  double ratio = 0;
  int refused = 0;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    const auto poses = MakePoses(8, 0, rng);
    const auto T = WeightedCircleSolve(poses, kTruth, {});
    ASSERT_TRUE(T);
    const ConsistencyTest test = TestConsistency(poses, *T, 0.0);
    ASSERT_TRUE(test.tested);
    EXPECT_EQ(test.dof, 5 * 8 - 6);
    ratio += test.chi2 / test.dof / trials;
    refused += !test.consistent;
  }
  EXPECT_GT(ratio, 0.9);
  EXPECT_LT(ratio, 1.1);
  EXPECT_LE(refused, 3);  // 0.3 expected at the level of 1 in 1000
}

// The weighted solve's spread over trials is what DetectionCovariance says, per axis, within 20 %
// either way (300 trials: the spread's own sampling error is 4 %).
TEST(Consistency, TheWeightedSolvesSpreadIsItsCovariance) {
  std::mt19937_64 rng(11);
  Eigen::Matrix<double, 6, 1> spread2 = Eigen::Matrix<double, 6, 1>::Zero(), sigma = spread2;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    const auto poses = MakePoses(8, 0, rng);
    const auto T = WeightedCircleSolve(poses, kTruth, {});
    ASSERT_TRUE(T);
    Eigen::Matrix<double, 6, 6> cov;
    double birge = 0;
    ASSERT_TRUE(DetectionCovariance(poses, *T, {}, &cov, &birge));
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() =
        RotationVectorFromMatrix(kTruth.RotationMatrix().transpose() * T->RotationMatrix());
    e.tail<3>() = T->translation() - kTruth.translation();
    spread2 += e.cwiseProduct(e) / trials;
    sigma += cov.diagonal().cwiseSqrt() / trials;
  }
  for (int i = 0; i < 6; ++i) {
    const double ratio = std::sqrt(spread2(i)) / sigma(i);
    EXPECT_GT(ratio, 0.8) << "axis " << i;
    EXPECT_LT(ratio, 1.25) << "axis " << i;
  }
}

// Two good poses and two mismatched ones: no three agree within their uncertainty, and the solve
// refuses instead of presenting a transform metres off.
TEST(Consistency, TwoGoodAndTwoMismatchedPosesAreRefused) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    const auto poses = MakePoses(4, 2, rng);
    const CalibrateSummary s = Calibrate(poses);
    EXPECT_EQ(s.outcome, CalibrateSummary::Outcome::kInconsistent) << "seed " << seed;
    EXPECT_EQ(s.code, ReasonCode::kDisagrees) << "seed " << seed;
    EXPECT_TRUE(s.Refused());
    for (const PoseVerdict& v : s.poses) EXPECT_FALSE(v.used) << v.id;
  }
}

// With the relative outlier test turned off, the gate alone finds the mismatched pose, sets it
// aside saying so, and solves from the rest, on every seed; the rest, consistent, is refused
// only as rarely as the test's level says (1 in 1000: 10 seeds, none expected).
TEST(Consistency, TheGateSetsAsideAMismatchedPoseTheRelativeTestMissed) {
  CalibrateOptions o;
  o.outlier_factor = 1e9;  // a pose is an outlier only above all three bounds
  int solved = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    const auto poses = MakePoses(8, 1, rng);
    const CalibrateSummary s = Calibrate(poses, o);
    EXPECT_TRUE(s.poses.back().inconsistent) << "seed " << seed;
    EXPECT_GT(s.poses.back().chi2, ConsistencyLimit(5)) << "seed " << seed;
    if (s.outcome != CalibrateSummary::Outcome::kOk) {
      std::printf("seed %d: %s\n", static_cast<int>(seed), s.message.c_str());
      continue;
    }
    ++solved;
    for (size_t i = 0; i + 1 < poses.size(); ++i) EXPECT_TRUE(s.poses[i].used) << poses[i].id;
    EXPECT_FALSE(s.poses.back().used);
    EXPECT_LT(TranslationDistance(s.T_camera_lidar, kTruth), 0.03) << "seed " << seed;
  }
  EXPECT_GE(solved, 9);
}

// Poses without covariances are not gated: the relative test's verdicts stand alone.
TEST(Consistency, PosesWithoutCovariancesAreNotTested) {
  std::mt19937_64 rng(5);
  auto poses = MakePoses(6, 0, rng);
  for (PosePair& p : poses) p.features[0].camera.centre_covariance.setZero();
  EXPECT_FALSE(TestConsistency(poses, kTruth, 0.0).tested);
  Eigen::Matrix<double, 6, 6> cov;
  double birge = 0;
  EXPECT_FALSE(DetectionCovariance(poses, kTruth, {}, &cov, &birge));
  EXPECT_FALSE(WeightedCircleSolve(poses, kTruth, {}));
}

}  // namespace
}  // namespace ringcal::extrinsic
