// ringcal's geometric ellipse fit (least squares, and with the ring detector's Huber loss) against
// cv::fitEllipse, cv::fitEllipseAMS and cv::fitEllipseDirect on the same noisy contour points
// (1-3 px, full and partial arcs): mean and median centre error, mean and median semi-axis error,
// the mean signed error of the semi-major axis (the bias), and time per fit.
// After each cell, the paired difference of ringcal's mean errors from the best OpenCV fit's, with
// its standard error (the same points for every fit, so trial by trial), to tell a real lead or
// deficit from the trials' own scatter.
//   ringcal_bench_ellipse [TRIALS=200]
// Environment: TAILS=1 also prints the 90th and 99th percentile and the largest axis error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "bench_stats.h"

#include "camera/camera_detector.h"
#include "camera/ellipse_fit.h"

using namespace ringcal;

namespace {

Ellipse FromRect(const cv::RotatedRect& r) {
  Ellipse e;
  e.centre = {r.center.x, r.center.y};
  e.a = r.size.width / 2.0;
  e.b = r.size.height / 2.0;
  if (e.b > e.a) std::swap(e.a, e.b);
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 200;
  using Fit = std::function<Ellipse(const std::vector<Eigen::Vector2d>&)>;
  auto cv_points = [](const std::vector<Eigen::Vector2d>& p) {
    std::vector<cv::Point2f> out;
    for (const auto& q : p) out.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    return out;
  };
  const std::vector<std::pair<const char*, Fit>> fits = {
      {"ringcal geometric",
       [](const auto& p) { return FitEllipseGeometric(p).value_or(Ellipse{}); }},
      {"ringcal Huber 1 px",
       [](const auto& p) {
         return FitEllipseGeometric(p, std::nullopt, RingEllipseFitOptions()).value_or(Ellipse{});
       }},
      {"cv::fitEllipse", [&](const auto& p) { return FromRect(cv::fitEllipse(cv_points(p))); }},
      {"cv::fitEllipseAMS",
       [&](const auto& p) { return FromRect(cv::fitEllipseAMS(cv_points(p))); }},
      {"cv::fitEllipseDirect",
       [&](const auto& p) { return FromRect(cv::fitEllipseDirect(cv_points(p))); }},
  };
  std::printf("%-22s %-6s %-5s %12s %12s %12s %12s %8s %10s\n", "fit", "noise", "arc",
              "centre mean", "centre med", "axes mean", "axes med", "a bias", "time [us]");
  // Mean and standard error of a[i] - b[i].
  auto paired = [](const std::vector<double>& a, const std::vector<double>& b) {
    double sum = 0, sum2 = 0;
    for (size_t i = 0; i < a.size(); ++i) sum += a[i] - b[i], sum2 += std::pow(a[i] - b[i], 2);
    const double n = static_cast<double>(a.size()), mean = sum / n;
    return std::make_pair(mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1)));
  };
  for (double noise : {1.0, 2.0, 3.0}) {
    for (double arc : {360.0, 180.0, 120.0}) {
      std::vector<std::vector<double>> cell_centres, cell_axes;  // per fit, per trial
      for (const auto& [name, fit] : fits) {
        std::mt19937_64 rng(7);  // the same points for every fit
        std::normal_distribution<double> g(0, noise);
        std::uniform_real_distribution<double> u(0, 1);
        double centre = 0, axes = 0, a_bias = 0, seconds = 0;
        std::vector<double> centres, axes_errors;
        for (int t = 0; t < trials; ++t) {
          Ellipse truth;
          truth.centre = {320 + 50 * u(rng), 240 + 50 * u(rng)};
          truth.a = 40 + 60 * u(rng);
          truth.b = truth.a * (0.5 + 0.45 * u(rng));
          truth.angle = M_PI * u(rng);
          const double start = 2 * M_PI * u(rng);
          std::vector<Eigen::Vector2d> pts;
          for (int i = 0; i < 120; ++i) {
            const Eigen::Vector2d n(g(rng), g(rng));
            pts.push_back(truth.PointAt(start + arc * M_PI / 180 * i / 120) + n);
          }
          const auto t0 = std::chrono::steady_clock::now();
          const Ellipse e = fit(pts);
          seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          centres.push_back((e.centre - truth.centre).norm());
          axes_errors.push_back(0.5 * (std::abs(e.a - truth.a) + std::abs(e.b - truth.b)));
          centre += centres.back() / trials;
          axes += axes_errors.back() / trials;
          a_bias += (e.a - truth.a) / trials;
        }
        std::printf("%-22s %-6.0f %-5.0f %12.3f %12.3f %12.3f %12.3f %8.3f %10.1f\n", name, noise,
                    arc, centre, bench::Percentile(centres, 0.5), axes,
                    bench::Percentile(axes_errors, 0.5), a_bias, 1e6 * seconds / trials);
        if (std::getenv("TAILS"))
          std::printf("   axes p90 %.2f p99 %.2f max %.2f\n", bench::Percentile(axes_errors, 0.9),
                      bench::Percentile(axes_errors, 0.99), bench::Percentile(axes_errors, 1.0));
        cell_centres.push_back(centres);
        cell_axes.push_back(axes_errors);
      }
      // Fits 0 to 2 are ringcal's; the best OpenCV fit by mean, for centre and axes apart.
      auto best_other = [&](const std::vector<std::vector<double>>& errors) {
        size_t best = 3;
        for (size_t f = 4; f < errors.size(); ++f)
          if (bench::Mean(errors[f]) < bench::Mean(errors[best])) best = f;
        return best;
      };
      const size_t bc = best_other(cell_centres), ba = best_other(cell_axes);
      const auto [dc, sc] = paired(cell_centres[0], cell_centres[bc]);
      const auto [da, sa] = paired(cell_axes[0], cell_axes[ba]);
      std::printf(
          "   ringcal geometric - best OpenCV: centre %+.4f +- %.4f (%s), axes %+.4f +- %.4f "
          "(%s)\n",
          dc, sc, fits[bc].first, da, sa, fits[ba].first);
    }
  }
  return 0;
}
