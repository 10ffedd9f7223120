// The circle fit's cost functors: residuals at hand-computed points, and Ceres' GradientChecker.
#include <ceres/gradient_checker.h>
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

TEST(CircleCost, BorderResidualsAtAHandComputedPoint) {
  // Circle centred at (5, 0, 0), axis -x, radius 0.23. The point (5.01, 0.3, 0.4) lies 0.01 off
  // the plane along the axis and 0.5 from the axis, so Pi1 = -0.01 and Pi2 = 0.5 - 0.23.
  const double centre[3] = {5, 0, 0}, angles[2] = {0, M_PI};
  CircleBorderCost cost(Eigen::Vector3d(5.01, 0.3, 0.4), 0.23, 0.01);
  double r[2];
  ASSERT_TRUE(cost(centre, angles, r));
  EXPECT_NEAR(r[0], -0.01 / 0.01, 1e-9);
  EXPECT_NEAR(r[1], (0.5 - 0.23) / 0.01, 1e-9);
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

void ExpectGradientsMatch(ceres::CostFunction* raw, std::vector<const double*> parameters) {
  std::unique_ptr<ceres::CostFunction> cost(raw);
  ceres::NumericDiffOptions numeric;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost.get(), no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  // Ceres' numeric derivatives are good to some 1e-5 here (checked by hand with central
  // differences): a tolerance of 1e-4 still catches any wrong term of the analytic Jacobian.
  EXPECT_TRUE(checker.Probe(parameters.data(), 1e-4, &results)) << results.error_log;
}

TEST(CircleCost, GradientsMatchNumericDifferentiation) {
  const double centre[3] = {4.9, 0.2, -0.05}, angles[2] = {0.1, 3.0}, radius[1] = {0.25};
  const Eigen::Vector3d p(5.1, 0.4, 0.12);
  ExpectGradientsMatch(CircleBorderCost::Create(p, 0.23, 0.01), {centre, angles});
  ExpectGradientsMatch(FreeRadiusBorderCost::Create(p, 0.01), {centre, angles, radius});
  ExpectGradientsMatch(BoardPlaneCost::Create(p, 0.02), {centre, angles});
}

}  // namespace
}  // namespace ringcal
