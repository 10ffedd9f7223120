// Projection through OpenCV's lens model, its inverse, and how far from the axis it can be trusted.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/projection.h"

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
  const double view = ViewRadius(k, 640, 480);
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
  EXPECT_NEAR(ViewRadius(Camera({}), 640, 480), 1.1 * std::hypot(320 / 500.0, 240 / 480.0), 1e-9);
  // k1 = -0.25 alone: r (1 - 0.25 r^2) grows up to r = 1.155, where it reaches 0.770; this
  // image's corners (0.81 from the centre) are beyond what the model can give, so the view is
  // all of the growing part.
  const Intrinsics folding = Camera({-0.25, 0, 0, 0, 0});
  const double view = ViewRadius(folding, 640, 480);
  EXPECT_NEAR(view, 1.0 / std::sqrt(0.75), 0.01);
  // A smaller image of the same lens, whose corners (0.5 from the centre) the model reaches:
  // 10 % beyond their undistorted radius.
  Intrinsics small = folding;
  small.fy = 500;
  small.cx = 199.5;
  small.cy = 149.5;
  const double corner = 0.5;
  double undistorted = corner;  // r (1 - 0.25 r^2) = corner, by fixed point
  for (int i = 0; i < 100; ++i) undistorted = corner / (1 - 0.25 * undistorted * undistorted);
  EXPECT_NEAR(ViewRadius(small, 400, 300), 1.1 * undistorted, 1e-6);
  EXPECT_TRUE(InView({0.5 * view, 0, 1}, view, 0.3));
  EXPECT_FALSE(InView({2.1, 0, 1}, view, 0.3));    // folded back inside the image by the model
  EXPECT_FALSE(InView({0.1, 0, 0.2}, view, 0.3));  // too close
  EXPECT_FALSE(InView({0, 0, -5}, view, 0.3));     // behind
}

}  // namespace
}  // namespace ringcal
