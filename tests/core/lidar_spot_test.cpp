// The hole as a real lidar sees it: dark returns read long (the black ring) and a beam that is a
// spot, which shrinks the hole (lidar/lidar_spot.h). Full figures: bench/lidar_models.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lidar/circle_fit.h"
#include "lidar/lidar_detector.h"
#include "lidar/lidar_spot.h"
#include "sim/lidar_presets.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"

namespace ringcal {
namespace {

constexpr double kRadius = 0.23;

// A board 3 m ahead facing the lidar, a 0.23 m hole at (3, 0.1, 0.2): its bright points, its dark
// ring (0.23 to 0.35 m) read `dark_bias` long along their beams, and 24 border points.
struct SyntheticBoard {
  std::vector<Eigen::Vector3d> bright, dark;
  std::vector<lidar::BorderPoint> border;
  Eigen::Vector3d centre{3.0, 0.1, 0.2};
};

SyntheticBoard Board(double dark_bias) {
  SyntheticBoard b;
  for (double y = -0.5; y <= 0.5; y += 0.02)
    for (double z = -0.5; z <= 0.5; z += 0.02) {
      const double r = std::hypot(y, z);
      if (r < kRadius) continue;
      const Eigen::Vector3d p = b.centre + Eigen::Vector3d(0, y, z);
      if (r < 0.35)
        b.dark.push_back(p + dark_bias * p.normalized());
      else
        b.bright.push_back(p);
    }
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    lidar::BorderPoint p;
    p.point = b.centre + kRadius * Eigen::Vector3d(0, std::cos(a), std::sin(a));
    b.border.push_back(p);
  }
  return b;
}

lidar::CircleFitOptions FitOptions() {
  lidar::CircleFitOptions o;
  o.radius = kRadius;
  o.border_sigma = 0.005;
  o.plane_sigma = 0.01;
  return o;
}

TEST(CircleFit, TheDarkRingReadLongKeepsItsOwnBiasAndLeavesThePlane) {
  const SyntheticBoard b = Board(0.012);
  const Eigen::Vector3d start = b.centre + Eigen::Vector3d(0.02, 0.01, -0.01);
  const auto fit = lidar::FitKnownRadiusCircle(b.border, b.bright, start,
                                               Eigen::Vector3d(-1, 0.05, 0), FitOptions(), b.dark);
  ASSERT_TRUE(fit.usable) << fit.verdict;
  EXPECT_NEAR(fit.dark_bias, 0.012, 0.001);
  EXPECT_LT((fit.centre - b.centre).norm(), 0.0005);
  EXPECT_GT(std::abs(fit.normal.x()), std::cos(0.05 * M_PI / 180));
  // The same dark points taken as bright pull the circle back along the beams: what the bias
  // parameter is for.
  std::vector<Eigen::Vector3d> all = b.bright;
  all.insert(all.end(), b.dark.begin(), b.dark.end());
  const auto pulled =
      lidar::FitKnownRadiusCircle(b.border, all, start, Eigen::Vector3d(-1, 0.05, 0), FitOptions());
  ASSERT_TRUE(pulled.usable);
  EXPECT_GT((pulled.centre - b.centre).norm(), 0.002);
}

TEST(CircleFit, TheRadiusFreedForASpotStaysWithinItsBounds) {
  // A border 9 mm inside the target's radius: freed by up to 6 mm, the fit stops at 6.
  SyntheticBoard b = Board(0.0);
  for (lidar::BorderPoint& p : b.border)
    p.point = b.centre + (p.point - b.centre) * (kRadius - 0.009) / kRadius;
  lidar::CircleFitOptions o = FitOptions();
  o.max_spot_shrink = 0.006;
  const auto fit =
      lidar::FitKnownRadiusCircle(b.border, b.bright, b.centre, Eigen::Vector3d(-1, 0, 0), o);
  ASSERT_TRUE(fit.usable) << fit.verdict;
  EXPECT_NEAR(fit.apparent_radius, kRadius - 0.006, 1e-6);
  o.max_spot_shrink = 0.02;
  const auto free =
      lidar::FitKnownRadiusCircle(b.border, b.bright, b.centre, Eigen::Vector3d(-1, 0, 0), o);
  EXPECT_NEAR(free.apparent_radius, kRadius - 0.009, 1e-4);
  o.max_spot_shrink = kRadius;  // a spot as wide as the hole is no option
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("shrink"), std::string::npos) << why;
}

// Eight poses of the simulator's VLP-16 (its spot as the real recording shows it) or of a ray
// lidar, 10 sweeps each, detected one by one.
struct Poses {
  std::vector<sim::SampledPose> truth;
  std::vector<lidar::LidarDetection> found;
  std::vector<lidar::LidarDetection*> Pointers() {
    std::vector<lidar::LidarDetection*> p;
    for (lidar::LidarDetection& d : found) p.push_back(&d);
    return p;
  }
  double MedianCentreErrorMm() const {
    std::vector<double> e;
    for (size_t i = 0; i < found.size(); ++i)
      if (found[i].usable)
        e.push_back(
            1000 *
            (found[i].centre - sim::BoardCentre(truth[i].scene.boards[0].T_lidar_board)).norm());
    std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
    return e.empty() ? INFINITY : e[e.size() / 2];
  }
};

Poses Detect(bool spot, uint64_t seed) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.lidar = *sim::LidarPreset("vlp16");
  if (!spot) o.lidar.beam_divergence_mrad = 0;
  o.ground_height = 1.7;
  o.poses = 8;
  o.seed = seed;
  std::mt19937_64 rng(o.seed);
  Poses p;
  auto sampled = sim::SamplePoses(o, rng);
  EXPECT_TRUE(sampled.ok()) << sampled.message();
  if (!sampled) return p;
  p.truth = *sampled;
  for (const sim::SampledPose& pose : p.truth) {
    std::vector<Scan> scans;
    for (int k = 0; k < 10; ++k) scans.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
    p.found.push_back(lidar::DetectLidarTarget(scans, sim::DatasetTarget(o.target)));
  }
  return p;
}

TEST(LidarSpot, AVlp16sSpotShowsOverItsPosesAndFittingForItBringsTheCentresIn) {
  Poses p = Detect(true, 1);
  ASSERT_EQ(p.found.size(), 8u);
  const double before = p.MedianCentreErrorMm();
  std::vector<Eigen::Vector3d> held;  // the detector's own, at the target's radius
  for (const lidar::LidarDetection& d : p.found) held.push_back(d.centre);
  const lidar::SpotEvidence spot = lidar::FitForLidarSpot(p.Pointers(), kRadius);
  EXPECT_TRUE(spot.Shows()) << spot.half_angle << " +- " << spot.sigma;
  // Less than the spot's half-angle: the black ring must cover enough of the spot to win the
  // return over what lies behind the hole (sim/lidar_sim.cpp), so the edge lies between (seeds 1
  // to 6: 0.7-1.4 mrad).
  EXPECT_GT(spot.half_angle, 0.0003);
  EXPECT_LT(spot.half_angle, 0.5e-3 * sim::LidarPreset("vlp16")->beam_divergence_mrad);
  EXPECT_GT(spot.sigma, 0.0);
  const double after = p.MedianCentreErrorMm();
  // Seeds 1 to 6 of this set: 2.8-3.9 mm before, 1.4-2.4 after, but for seed 6 (2.8, 2.6).
  EXPECT_LT(after, 0.7 * before);
  EXPECT_LT(after, 4.0);
  for (const lidar::LidarDetection& d : p.found) {
    if (!d.usable) continue;
    EXPECT_TRUE(d.spot_fitted);
    EXPECT_LE(d.apparent_radius, kRadius);
    EXPECT_GE(d.apparent_radius, kRadius - lidar::kMaxSpotHalfAngle * d.centre.norm() - 1e-9);
  }
  // The evidence gone (here: told there is none), each circle is fitted at the target's radius
  // again, as the detector fitted it.
  for (size_t i = 0; i < p.found.size(); ++i) {
    if (!p.found[i].usable) continue;
    ASSERT_TRUE(lidar::RefitLidarCircle(&p.found[i], false));
    EXPECT_FALSE(p.found[i].spot_fitted);
    EXPECT_LT((p.found[i].centre - held[i]).norm(), 1e-5) << i;
  }
}

TEST(LidarSpot, ARayLidarShowsNoneAndKeepsItsCircles) {
  Poses p = Detect(false, 1);
  std::vector<Eigen::Vector3d> centres;
  for (const lidar::LidarDetection& d : p.found) centres.push_back(d.centre);
  const lidar::SpotEvidence spot = lidar::FitForLidarSpot(p.Pointers(), kRadius);
  EXPECT_FALSE(spot.Shows()) << spot.half_angle << " +- " << spot.sigma;
  EXPECT_GE(spot.poses, 6);
  EXPECT_LT(std::abs(spot.half_angle), lidar::kSpotEvidenceSigmas * spot.sigma);
  // And not for want of evidence: a spot of 1 mrad half-angle, under half the VLP-16's, would
  // show over these poses.
  EXPECT_LT(lidar::kSpotEvidenceSigmas * spot.sigma, 0.001) << spot.sigma;
  EXPECT_GT(spot.sigma, 0.0);
  for (size_t i = 0; i < p.found.size(); ++i) {
    EXPECT_FALSE(p.found[i].spot_fitted);
    EXPECT_EQ(p.found[i].centre, centres[i]);
  }
}

}  // namespace
}  // namespace ringcal
