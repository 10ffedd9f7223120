// Camera-side accuracy with the true intrinsics given: centre and normal errors of the ring's
// circle in the camera frame against the simulator's truth, closed form and refined, and the time.
//   ringcal_bench_camera [SEEDS=20] [POSES=8] [K1=0]
// Environment: NOISE, BLUR, SS override the renderer's noise (grey levels), blur (px) and
// supersampling; RINGCAL_BENCH_LIDAR, _MOUNT and _LENS the rig (bench/rig_overrides.h);
// RINGCAL_BENCH_VERBOSE=1 prints each pose's edge offsets from the true ellipses.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_stats.h"
#include "render_overrides.h"
#include "rig_overrides.h"

#include "camera/camera_detector.h"
#include "camera/ellipse_fit.h"
#include "camera/projection.h"
#include "sim/camera_sim.h"
#include "sim/pose_sampler.h"

using namespace ringcal;
using bench::Percentile;

namespace {
double Deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI;
}
}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 8;
  const double k1 = argc > 3 ? std::atof(argv[3]) : 0.0;
  std::vector<double> centre_mm, normal_deg, closed_mm, closed_deg, depth_pct, inner_pct;
  int failed = 0;
  double seconds = 0;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  if (!bench::ApplyRigOverrides(&o)) return 1;
  if (k1 != 0) o.camera.distortion = {k1, 0, 0, 0, 0};
  bench::ApplyRenderOverrides(&o.render);
  std::vector<double> off_axis_deg;  // of the measured rings' centres
  const sim::CameraRenderer renderer(o.camera, o.render);
  double z2[3] = {0, 0, 0};  // sums of (centre error / reported sigma)^2 per camera axis
  int z_count = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = static_cast<uint64_t>(seed);
    o.poses = poses;
    std::mt19937_64 rng(o.seed);
    auto sampled = sim::SamplePoses(o, rng);
    if (!sampled) return 1;
    for (const sim::SampledPose& pose : *sampled) {
      const cv::Mat image = renderer.Render(pose.scene, o.T_camera_lidar, rng);
      const auto t0 = std::chrono::steady_clock::now();
      const CameraDetection det = DetectCameraTarget(image, o.camera, TargetSpec{});
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!det.usable) {
        ++failed;
        std::fprintf(stderr, "seed %d %s: %s\n", seed, pose.id.c_str(), det.verdict.c_str());
        continue;
      }
      const Rigid3 T = o.T_camera_lidar * pose.scene.boards[0].T_lidar_board;
      const Eigen::Vector3d c = sim::BoardCentre(T), n = sim::BoardNormal(T);
      centre_mm.push_back(1000 * (det.centre - c).norm());
      off_axis_deg.push_back(Deg(c.normalized(), Eigen::Vector3d::UnitZ()));
      for (int i = 0; i < 3; ++i)
        if (det.centre_covariance(i, i) > 0)
          z2[i] += std::pow(det.centre(i) - c(i), 2) / det.centre_covariance(i, i);
      ++z_count;
      normal_deg.push_back(Deg(det.normal, n));
      closed_mm.push_back(1000 * (det.closed_form.centre - c).norm());
      closed_deg.push_back(Deg(det.closed_form.normal, n));
      if (std::getenv("RINGCAL_BENCH_VERBOSE")) {
        for (int ring = 0; ring < 2; ++ring) {
          const double r = ring == 0 ? 0.33 : 0.23;
          std::vector<Eigen::Vector2d> truth;
          for (int i = 0; i < 360; ++i)
            truth.push_back(
                ProjectPoint(o.camera, T * Eigen::Vector3d(r * std::cos(i * M_PI / 180),
                                                           r * std::sin(i * M_PI / 180), 0)));
          const auto e = FitEllipseAlgebraic(truth);
          double sum = 0, signed_sum = 0;
          const auto& pts = ring == 0 ? det.outer_edges : det.inner_edges;
          for (const auto& q : pts) {
            const double dist = e->Distance(q);
            sum += dist;
            // outside the true ellipse: positive
            const Eigen::Vector2d d = q - e->centre;
            const double ca = std::cos(e->angle), sa = std::sin(e->angle);
            const double x = (ca * d.x() + sa * d.y()) / e->a,
                         y = (-sa * d.x() + ca * d.y()) / e->b;
            signed_sum += (x * x + y * y > 1 ? dist : -dist);
          }
          std::fprintf(stderr, "%s ring %d: %zu edges, mean |d| %.3f px, mean signed %.3f px\n",
                       pose.id.c_str(), ring, pts.size(), sum / pts.size(),
                       signed_sum / pts.size());
        }
      }
      depth_pct.push_back(100 * std::abs(det.centre.norm() - c.norm()) / c.norm());
      inner_pct.push_back(100 *
                          std::abs(det.inner_radius_measured / TargetSpec{}.inner_radius - 1));
    }
  }
  std::printf("camera side, true intrinsics%s: %zu poses measured, %d failed\n",
              k1 != 0 ? " (k1 given)" : "", centre_mm.size(), failed);
  std::printf("  off the axis deg:   median %.1f  p95 %.1f  max %.1f\n",
              Percentile(off_axis_deg, 0.5), Percentile(off_axis_deg, 0.95),
              Percentile(off_axis_deg, 1.0));
  std::printf("  refined centre mm:  median %.2f  p95 %.2f   normal deg: median %.3f  p95 %.3f\n",
              Percentile(centre_mm, 0.5), Percentile(centre_mm, 0.95), Percentile(normal_deg, 0.5),
              Percentile(normal_deg, 0.95));
  std::printf("  closed form mm:     median %.2f  p95 %.2f   normal deg: median %.3f  p95 %.3f\n",
              Percentile(closed_mm, 0.5), Percentile(closed_mm, 0.95), Percentile(closed_deg, 0.5),
              Percentile(closed_deg, 0.95));
  std::printf("  1-sigma check, RMS of centre error / reported sigma: x %.2f y %.2f z %.2f\n",
              std::sqrt(z2[0] / std::max(1, z_count)), std::sqrt(z2[1] / std::max(1, z_count)),
              std::sqrt(z2[2] / std::max(1, z_count)));
  std::printf("  depth error %%:      median %.3f  p95 %.3f\n", Percentile(depth_pct, 0.5),
              Percentile(depth_pct, 0.95));
  std::printf("  inner radius off %%: median %.3f  p95 %.3f  max %.3f (measured on the plane)\n",
              Percentile(inner_pct, 0.5), Percentile(inner_pct, 0.95), Percentile(inner_pct, 1.0));
  std::printf("  detection time:     %.1f ms per image\n",
              1000 * seconds / std::max<size_t>(1, centre_mm.size() + failed));
  return 0;
}
