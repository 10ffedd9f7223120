// The Jeffreys-penalised ellipse fit (camera/ellipse_penalised.h) and its use by the geometric
// fit on partial arcs: exact on exact points, and on noisy half arcs it pulls in the ellipses
// that come out too large, so that the fit halfway to it beats Box's correction alone and
// cv::fitEllipse.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "camera/ellipse_fit.h"
#include "camera/ellipse_penalised.h"
#include "ellipse_arcs.h"

namespace ringcal {
namespace {

using test::ArcPoints;

Ellipse Truth() {
  return test::ArcTestEllipse();
}

double AxesError(const Ellipse& e) {
  const Ellipse t = Truth();
  return 0.5 * (std::abs(e.a - t.a) + std::abs(e.b - t.b));
}

TEST(ArcCoverage, IsTheSpanOfTheParametersThePointsFollow) {
  std::mt19937_64 rng(1);
  EXPECT_NEAR(ArcCoverage(Truth(), ArcPoints(Truth(), 2.0, 180, 0, rng)), M_PI, 1e-6);
  EXPECT_NEAR(ArcCoverage(Truth(), ArcPoints(Truth(), -1.0, 120, 0, rng)), 2 * M_PI / 3, 1e-6);
  // Across the parameter's wrap-around, and a whole ring less one sample's step.
  EXPECT_NEAR(ArcCoverage(Truth(), ArcPoints(Truth(), 3.0, 357, 0, rng)), 357 * M_PI / 180, 1e-6);
  EXPECT_EQ(ArcCoverage(Truth(), {}), 0);
}

TEST(EllipsePenalised, IsExactOnExactPoints) {
  std::mt19937_64 rng(2);
  const auto pts = ArcPoints(Truth(), -M_PI / 2, 180, 0, rng);
  Ellipse start = Truth();
  start.centre += Eigen::Vector2d(0.5, -0.3);
  start.a += 1;
  const auto fit = FitEllipsePenalised(pts, start, 0, 0, 50);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->centre - Truth().centre).norm(), 1e-6);
  EXPECT_NEAR(fit->a, 70, 1e-6);
  EXPECT_NEAR(fit->b, 40, 1e-6);
  EXPECT_NEAR(fit->angle, 0.3, 1e-6);
  const auto geometric = FitEllipseGeometric(pts);  // halfway to it, on a half arc
  ASSERT_TRUE(geometric);
  EXPECT_NEAR(geometric->a, 70, 1e-6);
  EXPECT_NEAR(geometric->b, 40, 1e-6);
  EXPECT_LT(geometric->rms, 1e-6);
}

TEST(EllipsePenalised, StaysRegularAtACircle) {
  // The angle of a circle is undetermined; in the regular parameters its information is not.
  Ellipse circle = Truth();
  circle.b = circle.a;
  std::mt19937_64 rng(3);
  const auto pts = ArcPoints(circle, 0.4, 180, 0, rng);
  Ellipse start = circle;  // a circle too, as the unpenalised fit of such points is
  start.centre += Eigen::Vector2d(0.5, -0.3);
  const auto fit = FitEllipsePenalised(pts, start, 1e-20, 0, 50);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->centre - circle.centre).norm(), 1e-6);
  EXPECT_NEAR(fit->a, 70, 1e-6);
  EXPECT_NEAR(fit->b, 70, 1e-6);
}

TEST(EllipsePenalised, PullsInTheTooLargeFitsOfNoisyHalfArcs) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> where(0, 2 * M_PI);
  EllipseFitOptions plain, box;
  plain.correct_bias = false;
  box.penalise_partial_arcs = false;
  const int trials = 300;
  double box_a = 0, penalised_a = 0, box_axes = 0, halfway_axes = 0, opencv_axes = 0;
  for (int t = 0; t < trials; ++t) {
    const auto pts = ArcPoints(Truth(), where(rng), 180, 3.0, rng);
    const auto uncorrected = FitEllipseGeometric(pts, std::nullopt, plain);
    const auto corrected = FitEllipseGeometric(pts, std::nullopt, box);
    const auto halfway = FitEllipseGeometric(pts);
    ASSERT_TRUE(uncorrected && corrected && halfway);
    const double n = static_cast<double>(pts.size());
    const auto penalised = FitEllipsePenalised(
        pts, *uncorrected, uncorrected->rms * uncorrected->rms * n / (n - 5), 0, 50);
    ASSERT_TRUE(penalised);
    std::vector<cv::Point2f> cv_pts;
    for (const auto& p : pts) cv_pts.emplace_back(p.x(), p.y());
    const cv::RotatedRect r = cv::fitEllipse(cv_pts);
    Ellipse opencv;
    opencv.a = std::max(r.size.width, r.size.height) / 2.0;
    opencv.b = std::min(r.size.width, r.size.height) / 2.0;
    box_a += (corrected->a - Truth().a) / trials;
    penalised_a += (penalised->a - Truth().a) / trials;
    box_axes += AxesError(*corrected) / trials;
    halfway_axes += AxesError(*halfway) / trials;
    opencv_axes += AxesError(opencv) / trials;
  }
  EXPECT_LT(penalised_a, box_a - 0.2) << "px: the penalty shrinks the fits";
  EXPECT_LT(halfway_axes, box_axes);
  EXPECT_LT(halfway_axes, opencv_axes);
}

}  // namespace
}  // namespace ringcal
