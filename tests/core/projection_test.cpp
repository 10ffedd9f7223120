// Projection through the lens models (a pinhole with OpenCV's distortion, a fisheye), its inverse,
// and how far from the axis it can be trusted.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "camera/projection.h"
#include "sim/simulation_options.h"

namespace ringcal {
namespace {

Intrinsics Camera(std::vector<double> distortion) {
  Intrinsics k;
  k.fx = 500;
  k.fy = 480;
  k.cx = 319.5;
  k.cy = 239.5;
  k.distortion = std::move(distortion);
  return k;
}

TEST(Projection, NoPointsGiveNoPixelsWithOrWithoutALens) {
  for (const Intrinsics& k : {Camera({}), Camera({-0.25, 0.05, 0.001, -0.001})}) {
    EXPECT_TRUE(ProjectPoints(k, {}).empty());
    EXPECT_TRUE(UndistortPixels(k, {}).empty());
  }
}

TEST(Projection, PixelsTakenBackAreTheRaysWithinTheView) {
  const Intrinsics k = Camera({-0.25, 0.05, 0.001, -0.001});
  const double view = std::tan(ViewAngle(k, 640, 480));
  std::vector<Eigen::Vector3d> rays;
  for (double x : {-0.8, -0.3, 0.0, 0.4, 0.7})
    for (double y : {-0.5, 0.0, 0.45})
      if (std::hypot(x, y) <= view) rays.emplace_back(x, y, 1.0);
  ASSERT_GT(rays.size(), 10u);
  const auto pixels = ProjectPoints(k, rays);
  const auto back = UndistortPixels(k, pixels);
  for (size_t i = 0; i < rays.size(); ++i)
    EXPECT_LT((back[i] - rays[i].head<2>()).norm(), 1e-6) << rays[i].transpose();
}

TEST(Projection, TheViewEndsBeyondTheCornersOrWhereTheLensModelTurns) {
  // No lens: 10 % beyond the farthest corner.
  EXPECT_NEAR(ViewAngle(Camera({}), 640, 480),
              std::atan(1.1 * std::hypot(320 / 500.0, 240 / 480.0)), 1e-9);
  // k1 = -0.25 alone: r (1 - 0.25 r^2) grows up to r = 1.155, where it reaches 0.770; this
  // image's corners (0.81 from the centre) are beyond what the model can give, so the view is
  // all of the growing part.
  const Intrinsics folding = Camera({-0.25, 0, 0, 0, 0});
  const double view = ViewAngle(folding, 640, 480);
  EXPECT_NEAR(std::tan(view), 1.0 / std::sqrt(0.75), 0.01);
  // A smaller image of the same lens, whose corners (0.5 from the centre) the model reaches:
  // 10 % beyond their undistorted radius.
  Intrinsics small = folding;
  small.fy = 500;
  small.cx = 199.5;
  small.cy = 149.5;
  const double corner = 0.5;
  double undistorted = corner;  // r (1 - 0.25 r^2) = corner, by fixed point
  for (int i = 0; i < 100; ++i) undistorted = corner / (1 - 0.25 * undistorted * undistorted);
  EXPECT_NEAR(std::tan(ViewAngle(small, 400, 300)), 1.1 * undistorted, 1e-6);
  EXPECT_TRUE(InView({0.5 * std::tan(view), 0, 1}, view, 0.3));
  EXPECT_FALSE(InView({2.1, 0, 1}, view, 0.3));    // folded back inside the image by the model
  EXPECT_FALSE(InView({0.1, 0, 0.2}, view, 0.3));  // too close
  EXPECT_FALSE(InView({0, 0, -5}, view, 0.3));     // behind
}

// The simulator's fisheye: 1280 x 800, fx 820, the real recording's k1..k4.
Intrinsics Fisheye() {
  return sim::SimulationOptions::FisheyeCamera();
}

TEST(FisheyeProjection, AgreesWithCvFisheyeAndComesBackAsTheSameRays) {
  const Intrinsics k = Fisheye();
  std::vector<Eigen::Vector3d> points;
  std::vector<cv::Point3d> cv_points;
  for (double az = 0; az < 360; az += 30)
    for (double off : {0.0, 5.0, 20.0, 45.0, 60.0, 68.0}) {
      const double t = off * M_PI / 180, a = az * M_PI / 180;
      const Eigen::Vector3d p =
          3.0 * Eigen::Vector3d(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
      points.push_back(p);
      cv_points.emplace_back(p.x(), p.y(), p.z());
    }
  std::vector<cv::Point2d> expected;
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Vec4d D(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]);
  cv::fisheye::projectPoints(cv_points, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
  const std::vector<Eigen::Vector2d> pixels = ProjectPoints(k, points);
  const std::vector<Eigen::Vector3d> rays = PixelRays(k, pixels);
  std::vector<cv::Point2d> cv_pixels, cv_normalised;
  for (const Eigen::Vector2d& q : pixels) cv_pixels.emplace_back(q.x(), q.y());
  cv::fisheye::undistortPoints(cv_pixels, cv_normalised, K, D);
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(pixels[i].x(), expected[i].x, 1e-9) << i;
    EXPECT_NEAR(pixels[i].y(), expected[i].y, 1e-9) << i;
    EXPECT_LT((rays[i] - points[i].normalized()).norm(), 1e-10) << i;
    // cv::fisheye's inverse converges to 1e-8 or so; ours to the double's precision.
    EXPECT_NEAR(rays[i].x() / rays[i].z(), cv_normalised[i].x, 1e-6) << i;
    EXPECT_NEAR(rays[i].y() / rays[i].z(), cv_normalised[i].y, 1e-6) << i;
  }
}

TEST(FisheyeProjection, ReachesBeyondNinetyDegreesAndStopsWhereItsPolynomialTurns) {
  Intrinsics wide = Fisheye();
  wide.fx = wide.fy = 400;
  wide.distortion = {0, 0, 0, 0};  // equidistant: theta_d = theta, out to 180 deg
  const Eigen::Vector3d behind_side(1.0, 0.0, -0.2);  // 101 deg off the axis
  const Eigen::Vector2d px = ProjectPoint(wide, behind_side);
  EXPECT_NEAR(px.x() - wide.cx, 400 * std::atan2(1.0, -0.2), 1e-9);
  EXPECT_NEAR(px.y(), wide.cy, 1e-9);
  EXPECT_LT((PixelRays(wide, {px})[0] - behind_side.normalized()).norm(), 1e-10);
  EXPECT_NEAR(ViewAngle(wide, 1280, 800), 1.1 * std::hypot(640.6, 400.1) / 400, 0.01);
  // The real lens's polynomial grows to 69 deg only: a pixel beyond what it reaches has no ray,
  // and the view stops there though this image's corners are within.
  const Intrinsics real = Fisheye();
  const double turn = FisheyeTurn(real);
  EXPECT_NEAR(turn * 180 / M_PI, 69, 1.5);
  const double far = 1.01 * FisheyeRadius(real, turn) * real.fx;
  EXPECT_TRUE(PixelRays(real, {{real.cx + far, real.cy}})[0].isZero());
  const double view = ViewAngle(real, 1280, 800);
  EXPECT_GT(view, 60 * M_PI / 180);
  EXPECT_LE(view, turn);
  EXPECT_TRUE(InView({std::sin(1.0), 0, std::cos(1.0)}, view, 0.3));
  EXPECT_FALSE(InView({std::sin(1.3), 0, std::cos(1.3)}, view, 0.3));
}

TEST(FisheyeProjection, TheLensModelIsChecked) {
  Intrinsics k = Fisheye();
  std::string why;
  EXPECT_TRUE(k.Check(&why)) << why;
  k.distortion.push_back(0.0);
  EXPECT_FALSE(k.Check(&why));
  EXPECT_NE(why.find("fisheye lens takes 4"), std::string::npos) << why;
  k.distortion.clear();
  EXPECT_TRUE(k.Check(&why)) << why;
  EXPECT_TRUE(k.HasDistortion());  // a fisheye's pixels are never the pinhole's
  EXPECT_EQ(LensModelFromString(ToString(LensModel::kFisheye)), LensModel::kFisheye);
  EXPECT_FALSE(LensModelFromString("omni").has_value());
}

}  // namespace
}  // namespace ringcal
