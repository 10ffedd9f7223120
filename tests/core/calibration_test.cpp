// The whole chain on simulated rigs, in process: detections (lidar and camera, given intrinsics)
// then the solver, against the simulator's true T_camera_lidar (full figures:
// bench/extrinsic_accuracy.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "camera/camera_detector.h"
#include "extrinsic/calibrate.h"
#include "geometry/rotation.h"
#include "lidar/lidar_detector.h"
#include "pipeline/ring_pair.h"
#include "sim/camera_sim.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"
#include "test_util.h"

namespace ringcal {
namespace {

// The acceptance bounds (90th percentile) and what each seed must stay under here.
constexpr double kTranslationMm = 20.0;
constexpr double kRotationDeg = 0.4;

struct Rig {
  Rigid3 truth;
  std::vector<extrinsic::PosePair> pairs;
};

std::vector<Rig>* rigs = nullptr;

class SimulatedRigs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rigs = new std::vector<Rig>;
    for (int seed = 1; seed <= 4; ++seed) {
      sim::SimulationOptions o = sim::SimulationOptions::Default();
      o.seed = static_cast<uint64_t>(seed);
      std::mt19937_64 rng(o.seed);
      auto poses = sim::SamplePoses(o, rng);
      ASSERT_TRUE(poses.ok());
      const sim::CameraRenderer renderer(o.camera, o.render);
      Rig rig{o.T_camera_lidar, {}};
      for (const auto& pose : *poses) {
        std::vector<Scan> scans;
        for (int k = 0; k < o.scans_per_pose; ++k)
          scans.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
        const auto l = lidar::DetectLidarTarget(scans, TargetSpec{});
        const auto c = DetectCameraTarget(renderer.Render(pose.scene, o.T_camera_lidar, rng),
                                          o.camera, TargetSpec{});
        ASSERT_TRUE(l.usable && c.usable) << l.verdict << " / " << c.verdict;
        rig.pairs.push_back(pipeline::RingPair(pose.id, l, c, TargetSpec{}.inner_radius));
      }
      rigs->push_back(rig);
    }
  }
  static void TearDownTestSuite() {
    delete rigs;
    rigs = nullptr;
  }
};

TEST_F(SimulatedRigs, RefinementMeetsTheBoundsAndBeatsArunAndIcp) {
  std::vector<double> err[3], rot[3];
  int m = 0;
  for (auto method :
       {extrinsic::Method::kRefine, extrinsic::Method::kArun, extrinsic::Method::kIcp}) {
    for (const Rig& rig : *rigs) {
      extrinsic::CalibrateOptions o;
      o.method = method;
      o.leave_one_out = false;
      const auto s = extrinsic::Calibrate(rig.pairs, o);
      ASSERT_EQ(s.outcome, extrinsic::CalibrateSummary::Outcome::kOk) << s.message;
      err[m].push_back(TranslationDistance(s.T_camera_lidar, rig.truth));
      rot[m].push_back(RotationDistance(s.T_camera_lidar, rig.truth));
      if (method == extrinsic::Method::kRefine) {
        EXPECT_LT(1000 * err[m].back(), kTranslationMm);
        EXPECT_LT(RotationDistance(s.T_camera_lidar, rig.truth) * 180 / M_PI, kRotationDeg);
      }
    }
    ++m;
  }
  // On 4 seeds the translations of the refinement and ICP are too close to rank (20 seeds in
  // the benchmark: 3.7 against 6.4 mm); the rotations rank clearly.
  EXPECT_LT(test::Percentile(err[0], 0.5), test::Percentile(err[1], 0.5));
  EXPECT_LT(test::Percentile(rot[0], 0.5), test::Percentile(rot[1], 0.5));
  EXPECT_LT(test::Percentile(rot[0], 0.5), test::Percentile(rot[2], 0.5));
}

TEST_F(SimulatedRigs, ReportedSigmaIsOfTheSizeOfTheErrors) {
  // Per seed the error cannot be compared with a sigma; each axis' error must be within 4 sigma,
  // and over the 4 seeds' 24 axes the errors over their 1-sigma must not be small either: their
  // RMS is about 1 for an honest 1-sigma (one three times too large gives 0.33; an honest one falls
  // below 0.45 once in 600, even were the 24 errors only 12 independent ones). The spread over 20
  // seeds is the benchmark's.
  double sum2 = 0;
  int axes = 0;
  for (const Rig& rig : *rigs) {
    const auto s = extrinsic::Calibrate(rig.pairs);
    ASSERT_TRUE(s.covariance.has_value());
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = RotationVectorFromMatrix(rig.truth.RotationMatrix().transpose() *
                                           s.T_camera_lidar.RotationMatrix());
    e.tail<3>() = s.T_camera_lidar.translation() - rig.truth.translation();
    for (int k = 0; k < 6; ++k) {
      const double sigma = std::sqrt((*s.covariance)(k, k));
      EXPECT_LT(std::abs(e(k)), 4 * sigma + (k < 3 ? 1e-5 : 1e-3)) << "axis " << k;
      sum2 += std::pow(e(k) / sigma, 2);
      ++axes;
    }
  }
  EXPECT_GT(std::sqrt(sum2 / axes), 0.45) << "the 1-sigma is larger than the errors";
}

}  // namespace
}  // namespace ringcal
