// Intrinsics from the ring target: exact on noise-free views for each model it holds for, biased
// where the model is wrong (one focal length on a camera with two), and clear refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "camera/camera_detector.h"
#include "camera/ellipse_fit.h"
#include "camera/projection.h"
#include "camera/target_intrinsics.h"
#include "geometry/rigid3.h"
#include "geometry/rotation.h"
#include "sim/camera_sim.h"
#include "sim/pose_sampler.h"

namespace ringcal {
namespace {

Intrinsics Camera(double fx, double fy) {
  Intrinsics k;
  k.fx = fx;
  k.fy = fy;
  k.cx = 331.5;
  k.cy = 228.25;
  k.image_width = 640;
  k.image_height = 480;
  return k;
}

// Noise-free views of the 0.33/0.23 m ring at 2-4 m, tilted by up to 40 deg.
std::vector<RingView> Views(const Intrinsics& k, int n, double noise_px = 0, uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> tilt(-0.7, 0.7), lateral(-0.4, 0.4), depth(2.0, 4.0);
  std::normal_distribution<double> noise(0, noise_px);
  std::vector<RingView> views;
  for (int v = 0; v < n; ++v) {
    const Rigid3 T(MatrixFromRollPitchYaw(tilt(rng), tilt(rng), tilt(rng)) * RotationX(M_PI),
                   Eigen::Vector3d(lateral(rng), lateral(rng), depth(rng)));
    RingView view;
    view.id = "v" + std::to_string(v);
    for (int ring = 0; ring < 2; ++ring) {
      const double r = ring == 0 ? 0.33 : 0.23;
      auto& pts = ring == 0 ? view.outer_edges : view.inner_edges;
      for (int i = 0; i < 200; ++i) {
        const double a = 2 * M_PI * i / 200;
        pts.push_back(ProjectPoint(k, T * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0)) +
                      Eigen::Vector2d(noise(rng), noise(rng)) * (noise_px > 0 ? 1.0 : 0.0));
      }
      auto e = FitEllipseGeometric(pts);
      EXPECT_TRUE(e.has_value());
      (ring == 0 ? view.outer : view.inner) = *e;
    }
    views.push_back(view);
  }
  return views;
}

TargetIntrinsicsOptions Options(IntrinsicsSource model, const Intrinsics& k, bool pp_fixed,
                                bool refine) {
  TargetIntrinsicsOptions o;
  o.model = model;
  if (pp_fixed) o.principal_point = Eigen::Vector2d(k.cx, k.cy);
  o.image_width = k.image_width;
  o.image_height = k.image_height;
  o.refine = refine;
  return o;
}

void ExpectIntrinsics(const Intrinsics& got, const Intrinsics& want, double tol_px) {
  EXPECT_NEAR(got.fx, want.fx, tol_px);
  EXPECT_NEAR(got.fy, want.fy, tol_px);
  EXPECT_NEAR(got.cx, want.cx, tol_px);
  EXPECT_NEAR(got.cy, want.cy, tol_px);
}

TEST(TargetIntrinsics, ImagedCircularPointsLieOnTheImageOfTheAbsoluteConic) {
  const Intrinsics k = Camera(820, 805);
  const Eigen::Matrix3d Kinv = k.K().inverse();
  const Eigen::Matrix3d w = Kinv.transpose() * Kinv;
  for (const RingView& v : Views(k, 5)) {
    const auto points = ImagedCircularPoints(v.outer.Conic(), v.inner.Conic());
    ASSERT_EQ(points.size(), 2u) << v.id;
    for (const Eigen::Vector3cd& I : points) {
      const Eigen::Vector3cd In = I / I.norm();
      EXPECT_LT(std::abs((In.transpose() * w.cast<std::complex<double>>() * In)(0, 0)), 1e-9)
          << v.id;
    }
  }
}

TEST(TargetIntrinsics, LinearSolutionIsExactOnNoiseFreeViewsForEveryModelThatHolds) {
  const Intrinsics two = Camera(820, 805), one = Camera(810, 810);
  const auto views_two = Views(two, 6), views_one = Views(one, 6);
  for (bool pp_fixed : {true, false}) {
    SCOPED_TRACE(pp_fixed ? "principal point fixed" : "principal point free");
    auto r = EstimateIntrinsicsFromRings(
        views_two, Options(IntrinsicsSource::kTwoFocal, two, pp_fixed, false));
    ASSERT_TRUE(r.usable) << r.verdict;
    ExpectIntrinsics(r.linear, two, 1e-3);
    r = EstimateIntrinsicsFromRings(views_one,
                                    Options(IntrinsicsSource::kOneFocal, one, pp_fixed, false));
    ASSERT_TRUE(r.usable) << r.verdict;
    ExpectIntrinsics(r.linear, one, 1e-3);
  }
}

TEST(TargetIntrinsics, RefinementRecoversTheCameraFromNoisyEdges) {
  const Intrinsics k = Camera(820, 805);
  const auto views = Views(k, 10, 0.3);
  const auto r =
      EstimateIntrinsicsFromRings(views, Options(IntrinsicsSource::kTwoFocal, k, false, true));
  ASSERT_TRUE(r.usable) << r.verdict;
  EXPECT_NEAR(r.intrinsics.fx, k.fx, 0.01 * k.fx);
  EXPECT_NEAR(r.intrinsics.fy, k.fy, 0.01 * k.fy);
  EXPECT_NEAR(r.intrinsics.cx, k.cx, 8.0);
  EXPECT_NEAR(r.intrinsics.cy, k.cy, 8.0);
  EXPECT_NEAR(r.rms_px, 0.3, 0.03);  // the edge noise, found again
  for (int i = 0; i < 4; ++i) EXPECT_GT(r.sigma(i), 0.0);
  EXPECT_EQ(r.views_used.size(), 10u);
}

TEST(TargetIntrinsics, OneFocalOnACameraWithTwoIsBiased) {
  const Intrinsics k = Camera(820, 780);  // 5 % apart
  const auto views = Views(k, 8);
  const auto two =
      EstimateIntrinsicsFromRings(views, Options(IntrinsicsSource::kTwoFocal, k, true, true));
  const auto one =
      EstimateIntrinsicsFromRings(views, Options(IntrinsicsSource::kOneFocal, k, true, true));
  ASSERT_TRUE(two.usable && one.usable) << two.verdict << one.verdict;
  EXPECT_NEAR(two.intrinsics.fx, k.fx, 0.5);
  EXPECT_EQ(one.intrinsics.fx, one.intrinsics.fy);
  // The single focal length is off both true ones by more than 1 %, and the edges no longer fit.
  EXPECT_GT(std::abs(one.intrinsics.fx - k.fx), 0.01 * k.fx);
  EXPECT_GT(std::abs(one.intrinsics.fx - k.fy), 0.01 * k.fy);
  EXPECT_GT(one.rms_px, 10 * two.rms_px + 0.05);
}

// Rendered images of the simulator's camera (fx != fy), rings measured without intrinsics: the
// paper's two-focal model finds fx and fy (full figures: bench/intrinsics_accuracy.cpp).
TEST(TargetIntrinsics, TwoFocalOnRenderedViewsOfTheSimulatedCamera) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  const sim::CameraRenderer renderer(o.camera, o.render);
  for (uint64_t seed : {1u, 2u}) {
    o.seed = seed;
    o.poses = 10;
    std::mt19937_64 rng(seed);
    auto poses = sim::SamplePoses(o, rng);
    ASSERT_TRUE(poses.ok());
    std::vector<RingView> views;
    for (const sim::SampledPose& pose : *poses) {
      const CameraDetection d =
          MeasureCameraRing(renderer.Render(pose.scene, o.T_camera_lidar, rng), nullptr, {});
      ASSERT_TRUE(d.ring_measured) << pose.id << ": " << d.verdict;
      views.push_back({pose.id, d.outer, d.inner, d.outer_ideal, d.inner_ideal});
    }
    for (bool pp_fixed : {true, false}) {
      const auto r = EstimateIntrinsicsFromRings(
          views, Options(IntrinsicsSource::kTwoFocal, o.camera, pp_fixed, true));
      ASSERT_TRUE(r.usable) << r.verdict;
      const double tol = pp_fixed ? 0.015 : 0.03;
      EXPECT_NEAR(r.intrinsics.fx, o.camera.fx, tol * o.camera.fx) << seed << " " << pp_fixed;
      EXPECT_NEAR(r.intrinsics.fy, o.camera.fy, tol * o.camera.fy) << seed << " " << pp_fixed;
    }
  }
}

TEST(TargetIntrinsics, RefusesTooFewViewsAndTheGivenModel) {
  const Intrinsics k = Camera(820, 805);
  auto r = EstimateIntrinsicsFromRings(Views(k, 2),
                                       Options(IntrinsicsSource::kTwoFocal, k, false, true));
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.code, ReasonCode::kTooFewPoses) << r.verdict;
  r = EstimateIntrinsicsFromRings(Views(k, 4), Options(IntrinsicsSource::kGiven, k, false, true));
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.code, ReasonCode::kUnsupported) << r.verdict;
}

}  // namespace
}  // namespace ringcal
