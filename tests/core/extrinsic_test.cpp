// The extrinsic solver on synthetic circle pairs with known truth.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "extrinsic/arun.h"
#include "extrinsic/calibrate.h"
#include "extrinsic/point_cost.h"
#include "extrinsic/refine.h"
#include "geometry/rotation.h"
#include "sim/simulation_options.h"

namespace ringcal::extrinsic {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Poses of the target in the lidar frame, 3-8 m ahead, centres within +-height of the lidar's
// plane (a 4-layer lidar sees the target only near its own height), facing the lidar +-30 deg.
std::vector<PosePair> MakePoses(const Rigid3& T, int n, double height, double centre_noise,
                                double normal_noise_deg, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 1);
  auto jitter = [&](const Eigen::Vector3d& v, double s) -> Eigen::Vector3d {
    const Eigen::Vector3d e(g(rng), g(rng), g(rng));
    return v + s * e;
  };
  std::vector<PosePair> poses;
  for (int i = 0; i < n; ++i) {
    const double d = 5.5 + 2.5 * u(rng), az = 0.6 * u(rng);
    const Eigen::Vector3d c(d * std::cos(az), d * std::sin(az), height * u(rng));
    const Eigen::Vector3d normal =
        (RotationZ(30 * kDeg * u(rng)) * RotationY(15 * kDeg * u(rng)) * -c.normalized())
            .normalized();
    const Circle3 lidar{jitter(c, centre_noise),
                        jitter(normal, normal_noise_deg * kDeg).normalized(), 0.23};
    const Circle3 camera{jitter(T * c, centre_noise),
                         jitter(T.rotation() * normal, normal_noise_deg * kDeg).normalized(), 0.23};
    poses.push_back(CirclePair("p" + std::to_string(i + 1), lidar, camera));
  }
  return poses;
}

const Rigid3 kTruth = sim::SimulationOptions::Paper().T_camera_lidar;

TEST(Arun, RecoversAnExactTransformAndNeverAReflection) {
  std::mt19937_64 rng(1);
  const auto poses = MakePoses(kTruth, 7, 0.5, 0, 0, rng);
  auto T = ArunInitialGuess(poses);
  ASSERT_TRUE(T.ok());
  EXPECT_LT(TranslationDistance(*T, kTruth), 1e-9);
  EXPECT_LT(RotationDistance(*T, kTruth), 1e-9);
  // Centres exactly in one plane, centres only: the SVD's V U^T can be a reflection; the result
  // must still be the rotation.
  auto flat = MakePoses(kTruth, 5, 0.0, 0, 0, rng);
  ArunOptions centres_only;
  centres_only.normal_weight = 0;
  auto F = ArunInitialGuess(flat, centres_only);
  ASSERT_TRUE(F.ok());
  EXPECT_NEAR(F->RotationMatrix().determinant(), 1.0, 1e-12);
  EXPECT_LT(RotationDistance(*F, kTruth), 1e-6);
}

TEST(Refine, CentresAlongOneRayLeaveARotationFreeThatTheCirclesPin) {
  // Targets at one azimuth and height, at other distances: the centres lie nearly on a line, so
  // centres alone cannot tell a rotation about it; the normals and the circles' points can.
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0, 1);
  std::vector<PosePair> poses;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d c(3.0 + 0.8 * i, 0.5 + 0.01 * g(rng), 0.01 * g(rng));
    const Eigen::Vector3d n = (RotationZ((-30 + 10 * i) * kDeg) *
                               RotationY((i % 3 - 1) * 10 * kDeg) * Eigen::Vector3d(-1, 0, 0))
                                  .normalized();
    const Circle3 camera{
        kTruth * c + 0.002 * Eigen::Vector3d(g(rng), g(rng), g(rng)),
        (kTruth.rotation() * n + 0.003 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized(),
        0.23};
    poses.push_back(CirclePair(std::to_string(i), {c, n, 0.23}, camera));
  }
  ArunOptions centres_only;
  centres_only.normal_weight = 0;
  auto a = ArunInitialGuess(poses, centres_only);
  auto b = ArunInitialGuess(poses);
  ASSERT_TRUE(a.ok() && b.ok());
  const RefineSummary r = RefineExtrinsic(poses, *b);
  ASSERT_TRUE(r.usable) << r.verdict;
  EXPECT_GT(RotationDistance(*a, kTruth) / kDeg, 1.0)
      << "centres alone should leave a rotation loose";
  EXPECT_LT(RotationDistance(*b, kTruth) / kDeg, 0.5);
  EXPECT_LT(RotationDistance(r.T_camera_lidar, kTruth) / kDeg, 0.5);
}

TEST(Calibrate, FlagsExchangedCameraCirclesAndStillMeetsTheBounds) {
  std::mt19937_64 rng(3);
  auto poses = MakePoses(kTruth, 10, 0.15, 0.003, 0.3, rng);
  std::swap(poses[2].features[0].camera, poses[7].features[0].camera);  // two exchanged images
  const CalibrateSummary s = Calibrate(poses);
  ASSERT_EQ(s.outcome, CalibrateSummary::Outcome::kOk) << s.message;
  for (size_t i = 0; i < poses.size(); ++i) {
    const bool faulty = i == 2 || i == 7;
    EXPECT_EQ(s.poses[i].used, !faulty) << poses[i].id;
    if (faulty) {
      EXPECT_EQ(s.poses[i].code, ReasonCode::kDisagrees) << s.poses[i].reason;
    }
  }
  // The acceptance's 90th-percentile bounds.
  EXPECT_LT(TranslationDistance(s.T_camera_lidar, kTruth), 0.020);
  EXPECT_LT(RotationDistance(s.T_camera_lidar, kTruth) / kDeg, 0.4);
  ASSERT_TRUE(s.covariance.has_value());
  for (int k = 0; k < 6; ++k) EXPECT_GT((*s.covariance)(k, k), 0.0);
  // Leave-one-out: every used pose moved the result by something, none by much.
  for (const PoseVerdict& v : s.poses)
    if (v.used) {
      EXPECT_LT(v.loo_translation, 0.02) << v.id;
    }
}

// A pose whose sensors report features of different ids (a lidar hole against a camera board,
// say) pairs nothing: it is set aside by name, and the others solve as before.
TEST(Calibrate, APoseWithNoSharedFeatureIsSetAsideByName) {
  std::mt19937_64 rng(8);
  auto poses = MakePoses(kTruth, 8, 0.15, 0.003, 0.3, rng);
  const CalibrateSummary before = Calibrate(poses);
  ASSERT_EQ(before.outcome, CalibrateSummary::Outcome::kOk) << before.message;
  PosePair empty;
  empty.id = "unpaired";
  poses.insert(poses.begin() + 3, empty);
  const CalibrateSummary s = Calibrate(poses);
  ASSERT_EQ(s.outcome, CalibrateSummary::Outcome::kOk) << s.message;
  ASSERT_EQ(s.poses.size(), poses.size());
  EXPECT_EQ(s.poses[3].id, "unpaired");
  EXPECT_FALSE(s.poses[3].used);
  EXPECT_EQ(s.poses[3].code, ReasonCode::kNoCommonFeature) << s.poses[3].reason;
  EXPECT_EQ(s.poses[4].id, poses[4].id);  // the verdicts stay in the input's order
  EXPECT_LT(TranslationDistance(s.T_camera_lidar, before.T_camera_lidar), 1e-9);
  EXPECT_FALSE(s.edge_offset.has_value());  // circles have no board edges
}

TEST(Calibrate, FindsTheGoodHalfWhenHalfThePosesAreExchangedPairs) {
  // Four of eight poses wrong: a median over all poses no longer tells good from bad, the
  // consensus of the poses that agree with each other still does.
  std::mt19937_64 rng(11);
  auto poses = MakePoses(kTruth, 8, 0.15, 0.003, 0.3, rng);
  std::swap(poses[1].features[0].camera, poses[4].features[0].camera);
  std::swap(poses[2].features[0].camera, poses[6].features[0].camera);
  const CalibrateSummary s = Calibrate(poses);
  ASSERT_EQ(s.outcome, CalibrateSummary::Outcome::kOk) << s.message;
  for (size_t i = 0; i < poses.size(); ++i) {
    const bool faulty = i == 1 || i == 4 || i == 2 || i == 6;
    EXPECT_EQ(s.poses[i].used, !faulty) << poses[i].id;
    if (faulty) {
      EXPECT_EQ(s.poses[i].code, ReasonCode::kDisagrees) << s.poses[i].reason;
      EXPECT_GT(s.poses[i].residual_rms, 0.1) << poses[i].id;
    }
  }
  // As if the exchanged images had never been there.
  const CalibrateSummary clean = Calibrate({poses[0], poses[3], poses[5], poses[7]});
  ASSERT_EQ(clean.outcome, CalibrateSummary::Outcome::kOk) << clean.message;
  EXPECT_LT(TranslationDistance(s.T_camera_lidar, clean.T_camera_lidar), 1e-4);
  EXPECT_LT(TranslationDistance(s.T_camera_lidar, kTruth), 0.04);  // four poses only
  EXPECT_LT(RotationDistance(s.T_camera_lidar, kTruth) / kDeg, 0.4);
}

TEST(Calibrate, DegenerateInputIsNotPossibleWithAReason) {
  std::mt19937_64 rng(4);
  auto two = MakePoses(kTruth, 2, 0.2, 0.002, 0.2, rng);
  const auto s2 = Calibrate(two);
  EXPECT_EQ(s2.outcome, CalibrateSummary::Outcome::kNotPossible);
  EXPECT_EQ(s2.code, ReasonCode::kTooFewPoses) << s2.message;
  EXPECT_NE(s2.message.find("3 needed"), std::string::npos) << s2.message;  // the count needed

  auto line = MakePoses(kTruth, 6, 0.0, 0, 0, rng);
  for (size_t i = 0; i < line.size(); ++i) {  // centres along one ray from the lidar
    FeaturePair& f = line[i].features[0];
    f.lidar.centre = Eigen::Vector3d(3.0 + static_cast<double>(i), 0, 0);
    f.camera.centre = kTruth * f.lidar.centre;
  }
  const auto sl = Calibrate(line);
  EXPECT_EQ(sl.outcome, CalibrateSummary::Outcome::kNotPossible);
  EXPECT_EQ(sl.code, ReasonCode::kDegenerate) << sl.message;

  const auto few = Calibrate(MakePoses(kTruth, 4, 0.2, 0.002, 0.2, rng));
  ASSERT_EQ(few.outcome, CalibrateSummary::Outcome::kOk) << few.message;
  EXPECT_EQ(few.code, ReasonCode::kOk);
  ASSERT_FALSE(few.warnings.empty());
  EXPECT_EQ(few.warning_codes[0], ReasonCode::kTooFewPoses) << few.warnings[0];
  EXPECT_NE(few.warnings[0].find("6 or more"), std::string::npos);  // the count recommended
}

TEST(Calibrate, FewPosesSolveWithAWarningAndLeaveOneOutOnlyFromFour) {
  std::mt19937_64 rng(6);
  const auto poses = MakePoses(kTruth, 4, 0.2, 0.002, 0.2, rng);
  const CalibrateSummary three = Calibrate({poses[0], poses[1], poses[2]});
  ASSERT_EQ(three.outcome, CalibrateSummary::Outcome::kOk) << three.message;
  ASSERT_EQ(three.warnings.size(), 1u);
  EXPECT_NE(three.warnings[0].find("only 3 poses used"), std::string::npos) << three.warnings[0];
  EXPECT_NE(three.warnings[0].find("leaving one out needs 4 poses"), std::string::npos)
      << three.warnings[0];
  for (const PoseVerdict& v : three.poses) EXPECT_FALSE(v.loo_computed) << v.id;

  const CalibrateSummary four = Calibrate(poses);
  ASSERT_EQ(four.outcome, CalibrateSummary::Outcome::kOk) << four.message;
  ASSERT_EQ(four.warnings.size(), 1u);
  EXPECT_EQ(four.warnings[0].find("leaving one out"), std::string::npos) << four.warnings[0];
  for (const PoseVerdict& v : four.poses) {
    EXPECT_TRUE(v.loo_computed) << v.id;
    EXPECT_GT(v.loo_translation, 0.0) << v.id;
  }
  CalibrateOptions off;
  off.leave_one_out = false;
  for (const PoseVerdict& v : Calibrate(poses, off).poses) EXPECT_FALSE(v.loo_computed) << v.id;
}

TEST(Calibrate, ACancelStopsTheSolve) {
  std::mt19937_64 rng(5);
  const auto poses = MakePoses(kTruth, 8, 0.2, 0.003, 0.3, rng);
  std::atomic<bool> cancel{true};
  const auto s = Calibrate(poses, {}, &cancel);
  EXPECT_EQ(s.outcome, CalibrateSummary::Outcome::kCancelled);
}

// A cancel that comes while Ceres iterates (the workbench's Cancel during a solve) stops it from
// Ceres' iteration callback: the first round's solve is the last thing that ran.
TEST(Calibrate, ACancelDuringTheRefinementStopsItFromCeres) {
  std::mt19937_64 rng(5);
  const auto poses = MakePoses(kTruth, 8, 0.2, 0.003, 0.3, rng);
  std::atomic<bool> cancel{false};
  std::vector<std::string> stages;
  const auto s = Calibrate(poses, {}, &cancel, [&](const std::string& stage, double) {
    stages.push_back(stage);
    if (stage == "refining, round 1") cancel = true;  // after the round's own check
  });
  EXPECT_EQ(s.outcome, CalibrateSummary::Outcome::kCancelled);
  ASSERT_FALSE(stages.empty());
  EXPECT_EQ(stages.back(), "refining, round 1");
}

// And one during leave-one-out, after the solve itself, the last pose's solve included: cancelled,
// no transform presented.
TEST(Calibrate, ACancelDuringLeaveOneOutStopsIt) {
  std::mt19937_64 rng(5);
  const auto poses = MakePoses(kTruth, 8, 0.2, 0.003, 0.3, rng);
  for (const char* when : {"leave-one-out 2/8", "leave-one-out 8/8"}) {
    std::atomic<bool> cancel{false};
    std::string last;
    const auto s = Calibrate(poses, {}, &cancel, [&](const std::string& stage, double) {
      last = stage;
      if (stage == when) cancel = true;
    });
    EXPECT_EQ(s.outcome, CalibrateSummary::Outcome::kCancelled) << when;
    EXPECT_EQ(last, when);
  }
}

TEST(PointCost, TheResidualIsTheWeightedDifferenceOfThePoints) {
  const double pose[7] = {0.1, -0.2, 0.05, std::sqrt(1 - 0.01 - 0.04 - 0.0025), 0.3, -0.1, 2.0};
  const Eigen::Vector3d l(5, 1, -0.2), c(1, 2, 3);
  MatchedPointCost cost(l, c, Eigen::Matrix3d::Identity(), 0.5);
  double r[3];
  ASSERT_TRUE(cost(pose, r));
  const Eigen::Quaterniond q(pose[3], pose[0], pose[1], pose[2]);
  const Eigen::Vector3d expected = 0.5 * (c - (q * l + Eigen::Vector3d(0.3, -0.1, 2.0)));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r[i], expected(i), 1e-12);
}

}  // namespace
}  // namespace ringcal::extrinsic
