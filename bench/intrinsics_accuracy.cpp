// Intrinsics from the ring target (Gurdjos' imaged circular points, then the refinement over all
// views) against the simulator's true camera, for both of the paper's models with the principal
// point fixed at its true value and free, over seeds of VIEWS simulated views each.
//   ringcal_bench_intrinsics [SEEDS=20] [VIEWS=10]
// Environment: NOISE, BLUR, SS as for ringcal_bench_camera; RINGCAL_BENCH_VERBOSE=1 prints each
// estimate with its 1-sigma; the RMS of error / reported 1-sigma over seeds (1 when the sigma is
// right).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_stats.h"
#include "render_overrides.h"

#include "camera/camera_detector.h"
#include "camera/target_intrinsics.h"
#include "sim/camera_sim.h"
#include "sim/pose_sampler.h"

using namespace ringcal;
using bench::Percentile;

namespace {

struct Errors {
  std::vector<double> fx_pct, fy_pct, pp_px, lin_fx_pct, lin_fy_pct;
  double z2[4] = {0, 0, 0, 0};  // sum of (error / reported 1-sigma)^2 of fx, fy, cx, cy
  int failed = 0;
  double seconds = 0;
};

double Pct(double est, double truth) {
  return 100 * std::abs(est - truth) / truth;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int views = argc > 2 ? std::atoi(argv[2]) : 10;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  const Intrinsics& truth = o.camera;
  bench::ApplyRenderOverrides(&o.render);
  const sim::CameraRenderer renderer(o.camera, o.render);
  const char* names[4] = {"two-focal, principal point fixed", "two-focal, principal point free",
                          "one-focal, principal point fixed", "one-focal, principal point free"};
  Errors errors[4];
  int views_lost = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = static_cast<uint64_t>(seed);
    o.poses = views;
    std::mt19937_64 rng(o.seed);
    auto sampled = sim::SamplePoses(o, rng);
    if (!sampled) return 1;
    std::vector<RingView> rings;
    for (const sim::SampledPose& pose : *sampled) {
      const cv::Mat image = renderer.Render(pose.scene, o.T_camera_lidar, rng);
      const CameraDetection d = MeasureCameraRing(image, nullptr, TargetSpec{});
      if (!d.ring_measured) {
        ++views_lost;
        continue;
      }
      rings.push_back({pose.id, d.outer, d.inner, d.outer_ideal, d.inner_ideal});
    }
    for (int m = 0; m < 4; ++m) {
      TargetIntrinsicsOptions t;
      t.model = m < 2 ? IntrinsicsSource::kTwoFocal : IntrinsicsSource::kOneFocal;
      if (m % 2 == 0) t.principal_point = Eigen::Vector2d(truth.cx, truth.cy);
      t.image_width = truth.image_width;
      t.image_height = truth.image_height;
      const auto t0 = std::chrono::steady_clock::now();
      const TargetIntrinsicsResult r = EstimateIntrinsicsFromRings(rings, t);
      errors[m].seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!r.usable) {
        ++errors[m].failed;
        std::fprintf(stderr, "seed %d, %s: %s\n", seed, names[m], r.verdict.c_str());
        continue;
      }
      errors[m].fx_pct.push_back(Pct(r.intrinsics.fx, truth.fx));
      errors[m].fy_pct.push_back(Pct(r.intrinsics.fy, truth.fy));
      errors[m].lin_fx_pct.push_back(Pct(r.linear.fx, truth.fx));
      errors[m].lin_fy_pct.push_back(Pct(r.linear.fy, truth.fy));
      errors[m].pp_px.push_back(std::hypot(r.intrinsics.cx - truth.cx, r.intrinsics.cy - truth.cy));
      const double error[4] = {r.intrinsics.fx - truth.fx, r.intrinsics.fy - truth.fy,
                               r.intrinsics.cx - truth.cx, r.intrinsics.cy - truth.cy};
      for (int i = 0; i < 4; ++i)
        if (r.sigma(i) > 0) errors[m].z2[i] += std::pow(error[i] / r.sigma(i), 2);
      if (std::getenv("RINGCAL_BENCH_VERBOSE"))
        std::fprintf(stderr, "seed %d %s: fx %.2f fy %.2f cx %.2f cy %.2f (sigma %.2f %.2f)\n",
                     seed, names[m], r.intrinsics.fx, r.intrinsics.fy, r.intrinsics.cx,
                     r.intrinsics.cy, r.sigma(0), r.sigma(1));
    }
  }
  std::printf(
      "intrinsics from the target: %d seeds x %d views, true fx %.1f fy %.1f cx %.1f cy "
      "%.1f; %d views without a measured ring\n",
      seeds, views, truth.fx, truth.fy, truth.cx, truth.cy, views_lost);
  for (int m = 0; m < 4; ++m) {
    const Errors& e = errors[m];
    std::printf("  %s (%d failed):\n", names[m], e.failed);
    std::printf(
        "    refined  fx err %%: median %.3f p95 %.3f   fy err %%: median %.3f p95 %.3f   "
        "pp err px: median %.2f p95 %.2f\n",
        Percentile(e.fx_pct, 0.5), Percentile(e.fx_pct, 0.95), Percentile(e.fy_pct, 0.5),
        Percentile(e.fy_pct, 0.95), Percentile(e.pp_px, 0.5), Percentile(e.pp_px, 0.95));
    std::printf("    linear   fx err %%: median %.3f p95 %.3f   fy err %%: median %.3f p95 %.3f\n",
                Percentile(e.lin_fx_pct, 0.5), Percentile(e.lin_fx_pct, 0.95),
                Percentile(e.lin_fy_pct, 0.5), Percentile(e.lin_fy_pct, 0.95));
    const double n = static_cast<double>(std::max<size_t>(1, e.fx_pct.size()));
    std::printf(
        "    1-sigma check, RMS of error / reported sigma: fx %.2f fy %.2f cx %.2f cy %.2f\n",
        std::sqrt(e.z2[0] / n), std::sqrt(e.z2[1] / n), std::sqrt(e.z2[2] / n),
        std::sqrt(e.z2[3] / n));
    std::printf("    time: %.0f ms per estimate\n",
                1000 * e.seconds / std::max<size_t>(1, e.fx_pct.size() + e.failed));
  }
  return 0;
}
