// The intrinsics refined with the lidar's circles: wrong intrinsics pulled back to the camera's
// own, a 1-sigma that matches the spread over trials (bounded from both sides), the tests that
// decide whether the lidar's evidence is taken, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "camera/ellipse_fit.h"
#include "camera/projection.h"
#include "extrinsic/joint_refine.h"
#include "geometry/rotation.h"

namespace ringcal::extrinsic {
namespace {

Intrinsics Camera() {  // fx and fy 3.8 % apart, as the camera
  Intrinsics k;
  k.fx = 820;
  k.fy = 790;
  k.cx = 322.5;
  k.cy = 236;
  k.image_width = 640;
  k.image_height = 480;
  return k;
}

Rigid3 Truth() {
  return Rigid3(MatrixFromRollPitchYaw(0.02, -0.1, 0.03) *
                    (Eigen::Matrix3d() << 0, -1, 0, 0, 0, -1, 1, 0, 0).finished(),
                Eigen::Vector3d(0.1, -0.9, -1.5));
}

struct Rig {
  double edge_noise_px = 0.1;
  double lidar_noise_m = 0.002;     // centre, each axis
  double normal_noise_rad = 0.004;  // each axis in the plane
  double range_scale = 1.0;         // every lidar range multiplied by this (a range bias)
  int edges = 80;                   // per ring edge
};

// Ring poses at 3-8 m, tilted up to 35 deg, seen by `k`, with their lidar circles under `T`.
std::vector<JointPose> Poses(const Intrinsics& k, const Rigid3& T, const Rig& rig, int n,
                             uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> tilt(-0.6, 0.6), lateral(-0.25, 0.25), depth(3, 8);
  std::normal_distribution<double> g(0, 1);
  std::vector<JointPose> poses;
  for (int v = 0; v < n; ++v) {
    const double z = depth(rng);
    const Rigid3 board(MatrixFromRollPitchYaw(tilt(rng), tilt(rng), tilt(rng)) * RotationX(M_PI),
                       Eigen::Vector3d(lateral(rng) * z, lateral(rng) * z, z));
    JointPose p;
    p.view.id = "p" + std::to_string(v);
    for (int ring = 0; ring < 2; ++ring) {
      const double r = ring == 0 ? 0.33 : 0.23;
      auto& pts = ring == 0 ? p.view.outer_edges : p.view.inner_edges;
      for (int i = 0; i < rig.edges; ++i) {
        const double a = 2 * M_PI * i / rig.edges;
        pts.push_back(
            ProjectPoint(k, board * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0)) +
            rig.edge_noise_px * Eigen::Vector2d(g(rng), g(rng)));
      }
      const auto e = FitEllipseGeometric(pts);
      EXPECT_TRUE(e.has_value());
      (ring == 0 ? p.view.outer : p.view.inner) = *e;
    }
    const Rigid3 lidar_board = T.Inverse() * board;
    p.lidar_centre = rig.range_scale * lidar_board.translation() +
                     rig.lidar_noise_m * Eigen::Vector3d(g(rng), g(rng), g(rng));
    const Eigen::Vector3d n0 = lidar_board.RotationMatrix().col(2);
    const Eigen::Vector3d e1 = n0.unitOrthogonal(), e2 = n0.cross(e1);
    p.lidar_normal = (n0 + rig.normal_noise_rad * (g(rng) * e1 + g(rng) * e2)).normalized();
    p.lidar_centre_covariance = std::pow(rig.lidar_noise_m, 2) * Eigen::Matrix3d::Identity();
    p.lidar_normal_covariance =
        std::pow(rig.normal_noise_rad, 2) * (e1 * e1.transpose() + e2 * e2.transpose());
    poses.push_back(p);
  }
  return poses;
}

// The start a rings-only estimate would give: focal lengths 1.2 % long, the principal point
// 5-6 px off, and the transform solved with them (here: 40 mm and 0.3 deg off).
Intrinsics WrongStart(const Intrinsics& k) {
  Intrinsics s = k;
  s.fx *= 1.012;
  s.fy *= 1.012;
  s.cx -= 5.3;
  s.cy -= 6.3;
  return s;
}
Rigid3 WrongTransform(const Rigid3& T) {
  return Rigid3(T.RotationMatrix() * RotationY(0.005),
                T.translation() + Eigen::Vector3d(0.03, 0, 0.025));
}

TEST(JointRefine, TheLidarsCirclesPullWrongIntrinsicsBackToTheCamerasOwn) {
  const Intrinsics k = Camera();
  const Rigid3 T = Truth();
  const auto poses = Poses(k, T, Rig{}, 10, 1);
  const JointResult r = RefineIntrinsicsWithLidar(poses, WrongStart(k), WrongTransform(T), {});
  ASSERT_TRUE(r.usable) << r.verdict;
  // Started 1.2 % and 8 px off: within 3 of their 1-sigma, which is below 0.2 % and 1.5 px.
  const double e[4] = {r.intrinsics.fx - k.fx, r.intrinsics.fy - k.fy, r.intrinsics.cx - k.cx,
                       r.intrinsics.cy - k.cy};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(std::abs(e[i]), 3 * r.intrinsics_sigma(i)) << "intrinsic " << i;
    EXPECT_LT(r.intrinsics_sigma(i), i < 2 ? 0.002 * k.fx : 1.5) << "intrinsic " << i;
  }
  const Eigen::Vector3d dt = r.T_camera_lidar.translation() - T.translation();
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(dt(i)), 3 * std::sqrt(r.covariance(3 + i, 3 + i))) << "axis " << i;
  EXPECT_LT(TranslationDistance(r.T_camera_lidar, T), 0.01);
  EXPECT_LT(RotationDistance(r.T_camera_lidar, T), 0.1 * M_PI / 180);
  EXPECT_EQ(r.poses, 10);
  EXPECT_NEAR(r.edge_rms_px, 0.1 * std::sqrt(2.0), 0.05);  // the edges' noise, measured back
  // The lidar's residuals as its covariance says (0.5-2 times is what ten poses can tell apart).
  EXPECT_GT(r.lidar_scale, 0.5);
  EXPECT_LT(r.lidar_scale, 2.0);
}

TEST(JointRefine, OneSigmaMatchesTheSpreadOverTrials) {
  const Intrinsics k = Camera();
  const Rigid3 T = Truth();
  Eigen::Array<double, 7, 1> z2 = Eigen::Array<double, 7, 1>::Zero();
  const int trials = 16;
  for (int trial = 0; trial < trials; ++trial) {
    const auto poses = Poses(k, T, Rig{}, 8, 100 + trial);
    const JointResult r = RefineIntrinsicsWithLidar(poses, WrongStart(k), WrongTransform(T), {});
    ASSERT_TRUE(r.usable) << r.verdict;
    const double e[7] = {r.intrinsics.fx - k.fx,
                         r.intrinsics.fy - k.fy,
                         r.intrinsics.cx - k.cx,
                         r.intrinsics.cy - k.cy,
                         r.T_camera_lidar.translation().x() - T.translation().x(),
                         r.T_camera_lidar.translation().y() - T.translation().y(),
                         r.T_camera_lidar.translation().z() - T.translation().z()};
    for (int i = 0; i < 4; ++i) z2(i) += std::pow(e[i] / r.intrinsics_sigma(i), 2) / trials;
    for (int i = 0; i < 3; ++i)
      z2(4 + i) += std::pow(e[4 + i], 2) / r.covariance(3 + i, 3 + i) / trials;
  }
  // RMS of error over 1-sigma: 1 when the 1-sigma is right; 16 trials put it within about
  // 0.65-1.35, and a 1-sigma off by 2 either way falls outside 0.55-1.8.
  for (int i = 0; i < 7; ++i) {
    EXPECT_GT(std::sqrt(z2(i)), 0.55) << "parameter " << i;
    EXPECT_LT(std::sqrt(z2(i)), 1.8) << "parameter " << i;
  }
}

TEST(JointRefine, HausmansTestPassesConsistentLidarsAndRefusesARangeBias) {
  const Intrinsics k = Camera();
  const Rigid3 T = Truth();
  // The rings-only estimate is the truth with its own (larger) covariance: the test only sees
  // the difference, against cov_rings - cov_joint.
  Eigen::Matrix4d cov_rings = Eigen::Matrix4d::Zero();
  cov_rings.diagonal() << 64, 64, 25, 25;  // 8 px of focal, 5 px of principal point
  Rig biased;
  biased.range_scale = 1.01;  // every lidar range 1 % long
  int dof = 0;
  const JointResult good =
      RefineIntrinsicsWithLidar(Poses(k, T, Rig{}, 10, 3), WrongStart(k), T, {});
  const JointResult bad =
      RefineIntrinsicsWithLidar(Poses(k, T, biased, 10, 3), WrongStart(k), T, {});
  ASSERT_TRUE(good.usable && bad.usable) << good.verdict << bad.verdict;
  const double h_good =
      HausmanStatistic(k, cov_rings, good.intrinsics, good.intrinsics_covariance, &dof);
  EXPECT_EQ(dof, 4);
  EXPECT_LT(h_good, 18.47);  // chi-square, 4 degrees of freedom, at 0.001
  // A 1 % range bias reads as 1 % of focal length (8 px, one rings-only 1-sigma) ...
  EXPECT_NEAR(bad.intrinsics.fx / k.fx, 1.01, 0.002);
  // ... which only the file-or-truth test, with the joint's small covariance, can refuse.
  const Eigen::Vector4d d(bad.intrinsics.fx - k.fx, bad.intrinsics.fy - k.fy,
                          bad.intrinsics.cx - k.cx, bad.intrinsics.cy - k.cy);
  EXPECT_GT(DifferenceStatistic(d, bad.intrinsics_covariance, &dof), 18.47);
  // Held intrinsics take no part in Hausman's test.
  cov_rings.row(2).setZero();
  cov_rings.col(2).setZero();
  cov_rings.row(3).setZero();
  cov_rings.col(3).setZero();
  HausmanStatistic(k, cov_rings, good.intrinsics, good.intrinsics_covariance, &dof);
  EXPECT_EQ(dof, 2);
}

TEST(JointRefine, RadialTermsAreRecoveredWithAOneSigmaThatMatchesTheirSpread) {
  // A lens whose straight lines bow (barrel, 2-4 px at the rings' edges), seen without a file:
  // the edges are the image's own pixels, the start has no distortion.
  Intrinsics lens = Camera();
  lens.distortion = {-0.2, 0.08, 0, 0};
  const Rigid3 T = Truth();
  Intrinsics start = WrongStart(lens);
  start.distortion.clear();
  JointOptions radial;
  radial.radial_terms = 2;
  double z2 = 0, plain_fx = 0, radial_fx = 0;
  const int trials = 12;
  for (int trial = 0; trial < trials; ++trial) {
    const auto poses = Poses(lens, T, Rig{}, 10, 300 + trial);
    const JointResult r = RefineIntrinsicsWithLidar(poses, start, WrongTransform(T), radial);
    const JointResult plain = RefineIntrinsicsWithLidar(poses, start, WrongTransform(T), {});
    ASSERT_TRUE(r.usable && plain.usable) << r.verdict << plain.verdict;
    ASSERT_EQ(r.intrinsics.distortion.size(), 4u);
    EXPECT_TRUE(plain.intrinsics.distortion.empty());
    EXPECT_GT(r.distortion_sigma(0), 0);
    z2 += std::pow((r.intrinsics.distortion[0] - lens.distortion[0]) / r.distortion_sigma(0), 2) /
          trials;
    radial_fx += std::abs(r.intrinsics.fx - lens.fx) / trials;
    plain_fx += std::abs(plain.intrinsics.fx - lens.fx) / trials;
    EXPECT_NEAR(r.intrinsics.distortion[0], lens.distortion[0], 0.05) << "trial " << trial;
    EXPECT_NEAR(r.intrinsics.fx, lens.fx, 0.003 * lens.fx) << "trial " << trial;
  }
  // k1's error over its 1-sigma, RMS over 12 trials: about 0.6-1.4 when the 1-sigma is right.
  EXPECT_GT(std::sqrt(z2), 0.5);
  EXPECT_LT(std::sqrt(z2), 2.0);
  // Without the radial terms the lens's bow goes into the focal length.
  EXPECT_LT(2 * radial_fx, plain_fx);
  JointOptions o;
  o.radial_terms = 3;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("radial terms"), std::string::npos) << why;
}

TEST(JointRefine, RefusesTooFewPosesAndLidarCirclesWithoutCovariance) {
  const Intrinsics k = Camera();
  const Rigid3 T = Truth();
  auto poses = Poses(k, T, Rig{}, 3, 5);
  JointResult r = RefineIntrinsicsWithLidar(poses, k, T, {});
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.code, ReasonCode::kTooFewPoses) << r.verdict;
  poses = Poses(k, T, Rig{}, 5, 5);
  poses[2].lidar_centre_covariance.setZero();
  r = RefineIntrinsicsWithLidar(poses, k, T, {});
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.verdict.find("pose p2"), std::string::npos) << r.verdict;
  Intrinsics distorted = k;
  distorted.distortion = {0.1, 0, 0, 0};
  r = RefineIntrinsicsWithLidar(Poses(k, T, Rig{}, 5, 5), distorted, T, {});
  EXPECT_FALSE(r.usable);
  JointOptions o;
  o.inner_radius = 0.4;  // not inside the outer edge
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("outer radius"), std::string::npos);
}

}  // namespace
}  // namespace ringcal::extrinsic
