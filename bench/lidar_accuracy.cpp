// Lidar-side accuracy on simulated poses: centre and normal errors of the hole's circle against
// the simulator's truth, with and without the edge-bias correction, and the time per pose.
//   ringcal_bench_lidar [SEEDS=20] [POSES=8] [SCANS=10]
// Environment: RINGCAL_BENCH_LIDAR_NOISE=M (range noise), RINGCAL_BENCH_SECOND_BOARD=1 (a plain
// board beside the target in every pose), RINGCAL_BENCH_TILT_DEG=D (layer fan tilted by D deg;
// -2 puts the ground in view), RINGCAL_BENCH_VERBOSE=1 (one line a pose).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_stats.h"

#include "lidar/lidar_detector.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"

using namespace ringcal;
using bench::Percentile;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 8;
  const int scans = argc > 3 ? std::atoi(argv[3]) : 10;
  for (bool correct : {false, true}) {
    std::vector<double> centre_mm, normal_deg, plane_deg;
    int failed = 0;
    double seconds = 0;
    double z2[3] = {0, 0, 0};  // sums of (centre error / reported sigma)^2 per lidar axis
    for (int seed = 1; seed <= seeds; ++seed) {
      sim::SimulationOptions o = sim::SimulationOptions::Default();
      o.seed = static_cast<uint64_t>(seed);
      o.poses = poses;
      if (const char* noise = std::getenv("RINGCAL_BENCH_LIDAR_NOISE"))
        o.lidar.range_noise = std::atof(noise);
      // A plain board beside the target in every pose: is the right board found?
      if (std::getenv("RINGCAL_BENCH_SECOND_BOARD")) o.faults.second_board = poses;
      // A lidar tilted down sees the ground (0.5 m below it) in front of the wall.
      if (const char* tilt = std::getenv("RINGCAL_BENCH_TILT_DEG"))
        o.lidar.elevation_offset_deg = std::atof(tilt);
      std::mt19937_64 rng(o.seed);
      auto sampled = sim::SamplePoses(o, rng);
      if (!sampled) {
        std::fprintf(stderr, "seed %d: %s\n", seed, sampled.message().c_str());
        return 1;
      }
      for (const sim::SampledPose& pose : *sampled) {
        std::vector<Scan> s;
        for (int k = 0; k < scans; ++k) s.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
        TargetSpec target;
        lidar::LidarDetectionOptions d;
        d.correct_edge_bias = correct;
        const auto t0 = std::chrono::steady_clock::now();
        const lidar::LidarDetection det = lidar::DetectLidarTarget(s, target, d);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!det.usable) {
          ++failed;
          std::fprintf(stderr, "seed %d %s: %s\n", seed, pose.id.c_str(), det.verdict.c_str());
          continue;
        }
        const Rigid3& T = pose.scene.boards[0].T_lidar_board;
        centre_mm.push_back(1000 * (det.centre - sim::BoardCentre(T)).norm());
        for (int i = 0; i < 3; ++i)
          if (det.centre_covariance(i, i) > 0)
            z2[i] +=
                std::pow(det.centre(i) - sim::BoardCentre(T)(i), 2) / det.centre_covariance(i, i);
        double spread = 0;  // sum of squared in-plane heights about their mean
        {
          const Eigen::Vector3d n = sim::BoardNormal(T);
          const Eigen::Vector3d v = n.cross(n.cross(Eigen::Vector3d::UnitZ())).normalized();
          double mean = 0;
          for (const auto& p : det.board_points) mean += p.dot(v) / det.board_points.size();
          for (const auto& p : det.board_points) spread += std::pow(p.dot(v) - mean, 2);
        }
        if (std::getenv("RINGCAL_BENCH_VERBOSE"))
          std::fprintf(stderr, "tilt sigma bound %.3f deg; ",
                       0.02 / std::sqrt(spread) * 180 / M_PI);
        if (std::getenv("RINGCAL_BENCH_VERBOSE"))
          std::fprintf(
              stderr, "%s d=%.1f m board=%zu border=%zu normal err=%.3f deg centre err=%.1f mm\n",
              pose.id.c_str(), sim::BoardCentre(T).norm(), det.board_points.size(),
              det.border.size(),
              std::acos(std::clamp(det.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) * 180 / M_PI,
              1000 * (det.centre - sim::BoardCentre(T)).norm());
        plane_deg.push_back(
            std::acos(std::clamp(det.board_plane.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) *
            180 / M_PI);
        normal_deg.push_back(std::acos(std::clamp(det.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) *
                             180 / M_PI);
      }
    }
    const int n = static_cast<int>(centre_mm.size());
    std::printf("edge-bias correction %s: %d poses measured, %d failed\n", correct ? "on " : "off",
                n, failed);
    std::printf("  centre error mm:  median %.2f  p95 %.2f  max %.2f\n", Percentile(centre_mm, 0.5),
                Percentile(centre_mm, 0.95), Percentile(centre_mm, 1.0));
    std::printf("  normal error deg: median %.3f  p95 %.3f  max %.3f\n",
                Percentile(normal_deg, 0.5), Percentile(normal_deg, 0.95),
                Percentile(normal_deg, 1.0));
    std::printf("  1-sigma check, RMS of centre error / reported sigma: x %.2f y %.2f z %.2f\n",
                std::sqrt(z2[0] / std::max(1, n)), std::sqrt(z2[1] / std::max(1, n)),
                std::sqrt(z2[2] / std::max(1, n)));
    std::printf("  board plane alone: median %.3f  p95 %.3f deg\n", Percentile(plane_deg, 0.5),
                Percentile(plane_deg, 0.95));
    std::printf("  detection time:   %.1f ms per pose (%d scans)\n",
                1000 * seconds / std::max(1, n + failed), scans);
  }
  return 0;
}
