// The circle fit's cost functors: residuals at hand-computed points (their derivatives are Ceres'
// automatic ones, which need no test here), and a derivative that must stay finite.
#include <ceres/cost_function.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lidar/circle_cost.h"

namespace ringcal {
namespace {

using lidar::BoardPlaneCost;
using lidar::CircleBorderCost;
using lidar::FreeRadiusBorderCost;

TEST(CircleCost, AxisAnglesGiveTheDocumentedNormal) {
  const double angles[2] = {0.0, M_PI};  // facing back toward the lidar along -x
  double n[3];
  lidar::CircleAxis(angles, n);
  EXPECT_NEAR(n[0], -1.0, 1e-15);
  EXPECT_NEAR(n[1], 0.0, 1e-15);
  EXPECT_NEAR(n[2], 0.0, 1e-15);
}

TEST(CircleCost, BorderResidualIsTheBeamsCrossingOfThePlaneFromTheCircle) {
  // Circle centred at (5, 0, 0), axis -x, radius 0.23. The point (5, 0.3, 0.4) is on the plane,
  // 0.5 from the axis: Pi2 = 0.5 - 0.23. The point (10, 0.6, 0.8) is on the same beam, twice as
  // far: its beam crosses the plane at the same place, and the residual is the same.
  const double centre[3] = {5, 0, 0}, angles[2] = {0, M_PI};
  double r[1];
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(5, 0.3, 0.4), Eigen::Vector3d(10, 0.6, 0.8)}) {
    CircleBorderCost cost(p, 0.23, 0.01);
    ASSERT_TRUE(cost(centre, angles, r));
    EXPECT_NEAR(r[0], (0.5 - 0.23) / 0.01, 1e-9) << p.transpose();
  }
  // A plane moved 1 m nearer (x = 4): the beam through (5, 0.3, 0.4) crosses it at 0.8 of the
  // way, 0.4 from the axis.
  const double nearer[3] = {4, 0, 0};
  CircleBorderCost cost(Eigen::Vector3d(5, 0.3, 0.4), 0.23, 0.01);
  ASSERT_TRUE(cost(nearer, angles, r));
  EXPECT_NEAR(r[0], (0.4 - 0.23) / 0.01, 1e-9);
}

TEST(CircleCost, BoardPlaneResidualIsTheDistanceAlongTheBeam) {
  // Plane x = 5 facing -x; the point (6, 0, 0) is 1 m behind it along its own beam (+x), and
  // (6, 6, 0) is sqrt(2) * ... along its beam: the beam from 0 meets x = 5 at 5/6 of the point.
  const double centre[3] = {5, 0, 0}, angles[2] = {0, M_PI};
  double r[1];
  BoardPlaneCost straight(Eigen::Vector3d(6, 0, 0), 1.0);
  ASSERT_TRUE(straight(centre, angles, r));
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  BoardPlaneCost oblique(Eigen::Vector3d(6, 6, 0), 1.0);
  ASSERT_TRUE(oblique(centre, angles, r));
  EXPECT_NEAR(r[0], std::hypot(6.0, 6.0) / 6.0, 1e-12);
}

TEST(CircleCost, TheFreeRadiusResidualIsTheFixedOnesAtThatRadius) {
  const double centre[3] = {4.9, 0.2, -0.05}, angles[2] = {0.1, 3.0};
  const Eigen::Vector3d p(5.1, 0.4, 0.12);
  for (const double radius : {0.2, 0.25, 0.3}) {
    double fixed[1], free[1];
    ASSERT_TRUE(CircleBorderCost(p, radius, 0.01)(centre, angles, fixed));
    ASSERT_TRUE(FreeRadiusBorderCost(p, 0.01)(centre, angles, &radius, free));
    EXPECT_DOUBLE_EQ(fixed[0], free[0]) << radius;
  }
}

// A border point on the circle's axis (a degenerate start, or a point through the hole's
// middle): the residual's derivative stays finite, which the solver needs to move off it.
TEST(CircleCost, TheDerivativeOnTheAxisItselfIsFinite) {
  const double centre[3] = {5, 0, 0}, angles[2] = {0, M_PI};
  const double* parameters[] = {centre, angles};
  std::unique_ptr<ceres::CostFunction> cost(
      CircleBorderCost::Create(Eigen::Vector3d(5, 0, 0), 0.23, 0.01));
  double residual[1], d_centre[3], d_angles[2];
  double* jacobians[] = {d_centre, d_angles};
  ASSERT_TRUE(cost->Evaluate(parameters, residual, jacobians));
  EXPECT_NEAR(residual[0], -0.23 / 0.01, 1e-6);
  for (const double d : {d_centre[0], d_centre[1], d_centre[2], d_angles[0], d_angles[1]})
    EXPECT_TRUE(std::isfinite(d));
}

}  // namespace
}  // namespace ringcal
