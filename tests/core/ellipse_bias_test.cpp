// The geometric ellipse fit's second-order bias (camera/ellipse_bias.h): none on exact points,
// the size of the measured bias on noisy half arcs, and gone once the fit subtracts it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "camera/ellipse_bias.h"
#include "camera/ellipse_fit.h"
#include "ellipse_arcs.h"

namespace ringcal {
namespace {

Ellipse Truth() {
  return test::ArcTestEllipse();
}

// 120 points on the half of the ellipse around one end of its major axis.
std::vector<Eigen::Vector2d> HalfArc(const Ellipse& e, double noise_px, std::mt19937_64& rng) {
  return test::ArcPoints(e, -M_PI / 2, 180, noise_px, rng);
}

Eigen::Matrix<double, 5, 1> BiasOf(const Ellipse& fit, const std::vector<Eigen::Vector2d>& pts) {
  std::vector<double> phi(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) fit.Distance(pts[i], &phi[i]);
  const double e[5] = {fit.centre.x(), fit.centre.y(), fit.a, fit.b, fit.angle};
  return GeometricEllipseFitBias(e, phi, pts);
}

TEST(EllipseFitBias, IsZeroOnExactPoints) {
  std::mt19937_64 rng(1);
  const auto pts = HalfArc(Truth(), 0.0, rng);
  EllipseFitOptions plain;
  plain.correct_bias = false;
  const auto fit = FitEllipseGeometric(pts, std::nullopt, plain);
  ASSERT_TRUE(fit);
  EXPECT_LT(BiasOf(*fit, pts).norm(), 1e-9);
  const auto corrected = FitEllipseGeometric(pts);
  ASSERT_TRUE(corrected);
  EXPECT_NEAR(corrected->a, 70, 1e-6);
  EXPECT_NEAR(corrected->b, 40, 1e-6);
}

TEST(EllipseFitBias, PredictsTheMeasuredBiasOfHalfArcsAndTheCorrectionRemovesIt) {
  const Ellipse truth = Truth();
  std::mt19937_64 rng(5);
  EllipseFitOptions plain, box;
  plain.correct_bias = false;
  box.penalise_partial_arcs = false;  // Box's correction alone
  const int trials = 400;
  double measured = 0, predicted = 0, corrected = 0;
  for (int t = 0; t < trials; ++t) {
    const auto pts = HalfArc(truth, 2.5, rng);
    const auto fit = FitEllipseGeometric(pts, std::nullopt, plain);
    const auto fixed = FitEllipseGeometric(pts, std::nullopt, box);
    ASSERT_TRUE(fit && fixed);
    measured += (fit->a - truth.a) / trials;
    predicted += BiasOf(*fit, pts)(2) / trials;
    corrected += (fixed->a - truth.a) / trials;
  }
  // The uncorrected semi-major axis comes out long by several standard errors of the mean.
  EXPECT_GT(measured, 0.4) << "px";
  EXPECT_NEAR(predicted, measured, 0.3 * measured);
  EXPECT_LT(std::abs(corrected), 0.3 * measured);
}

}  // namespace
}  // namespace ringcal
