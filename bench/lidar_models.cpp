// The lidar side on every simulated lidar (sim/lidar_presets.h): for each preset, the share of
// poses used, the clean poses refused, the hole's centre and normal errors against the
// simulator's truth, the normal's error against the least any estimate from the board points can
// have (n/bound), and the detection time per pose. Poses are the simulator's own (a board
// whose hole at least 2 layers cross, or wholly inside a rosette's field of view), with the
// ground `MOUNT` metres below the lidar.
//   ringcal_bench_lidar_models [SEEDS=20] [POSES=8] [SCANS=0: the preset's own] [PRESET|all]
// Environment: RINGCAL_BENCH_MOUNT=M (default 1.7), RINGCAL_BENCH_FIRST_SEED=K (default 1: seeds
// K to K + SEEDS - 1), RINGCAL_BENCH_VERBOSE=1 (each refusal, and each hole more than 10 mm off),
// RINGCAL_BENCH_DUMP=1 (with it, those holes' error along and across the board and their border
// points, in the board's plane about the true centre).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_stats.h"

#include "common/quiet_libraries.h"
#include "lidar/circle_fit.h"
#include "lidar/lidar_detector.h"
#include "lidar/lidar_spot.h"
#include "sim/lidar_presets.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"
#include "sim/simulation_options.h"

using namespace ringcal;
using bench::Percentile;

namespace {

// rad: the smallest 1-sigma (root of the covariance's trace) any unbiased estimate of the board's
// normal can have from its points (the Cramer-Rao bound of a plane fit whose noise is the range
// noise along each beam), about the true plane.
double NormalBound(const std::vector<Eigen::Vector3d>& board, const Eigen::Vector3d& n,
                   double range_noise) {
  Eigen::Vector3d u, v;
  lidar::PlaneBasis(n, &u, &v);
  Eigen::Matrix3d fisher = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : board) {
    const double along = range_noise * std::abs(n.dot(p.normalized()));  // noise across the plane
    const Eigen::Vector3d j(p.dot(u), p.dot(v), 1.0);
    fisher += j * j.transpose() / (along * along);
  }
  const Eigen::Matrix3d c = fisher.inverse();
  return std::sqrt(c(0, 0) + c(1, 1));
}

// Scans a pose by default: the paper's 10; 3 sweeps of a spinning lidar of many layers; 5 scans
// of 0.1 s (0.5 s) of a rosette.
int DefaultScans(const sim::LidarModel& m) {
  if (m.pattern == sim::ScanPattern::kRosette) return 5;
  return m.layers <= 8 ? 10 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 8;
  const int scans_arg = argc > 3 ? std::atoi(argv[3]) : 0;
  const std::string only = argc > 4 ? argv[4] : "all";
  const double mount =
      std::getenv("RINGCAL_BENCH_MOUNT") ? std::atof(std::getenv("RINGCAL_BENCH_MOUNT")) : 1.7;
  const bool verbose = std::getenv("RINGCAL_BENCH_VERBOSE") != nullptr;
  const int first_seed = std::getenv("RINGCAL_BENCH_FIRST_SEED")
                             ? std::atoi(std::getenv("RINGCAL_BENCH_FIRST_SEED"))
                             : 1;
  // c/sig, n/sig: the median error over the detection's own 1-sigma (the root of its
  // covariance's trace): about 0.9 for a 3-d centre, 0.8 for a normal (2 free directions) when the
  // estimator does what the data allow and says so. n/bound: the median normal error over
  // NormalBound's: 0.67 (one direction much worse known than the other) to 0.83 (both alike) for
  // an estimator that draws from the board points all they can tell, more for one that does not.
  std::printf("%-12s %5s %6s %8s %8s %8s %9s %6s %6s %7s %9s %9s\n", "lidar", "scans", "poses",
              "used %", "c med mm", "c p95 mm", "n med deg", "c/sig", "n/sig", "n/bound", "ms/pose",
              "points");
  for (const std::string& name : sim::LidarPresetNames()) {
    if (only != "all" && only != name) continue;
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    o.lidar = *sim::LidarPreset(name);
    o.ground_height = mount;
    o.poses = poses;
    const int scans = scans_arg > 0 ? scans_arg : DefaultScans(o.lidar);
    std::vector<double> centre_mm, normal_deg, centre_ratio, normal_ratio, normal_bound;
    int total = 0, refused = 0;
    double seconds = 0, points = 0;
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      o.seed = static_cast<uint64_t>(seed);
      std::mt19937_64 rng(o.seed);
      auto sampled = sim::SamplePoses(o, rng);
      if (!sampled) {
        std::fprintf(stderr, "%s seed %d: %s\n", name.c_str(), seed, sampled.message().c_str());
        return 1;
      }
      // Every pose detected, then the lidar's spot measured over them all and their circles
      // fitted for it, as a session does (pipeline/session.cpp).
      const TargetSpec target = sim::DatasetTarget(o.target);
      std::vector<lidar::LidarDetection> detections;
      for (const sim::SampledPose& pose : *sampled) {
        std::vector<Scan> s;
        for (int k = 0; k < scans; ++k) s.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
        for (const Scan& scan : s) points += static_cast<double>(scan.points.size());
        const auto t0 = std::chrono::steady_clock::now();
        detections.push_back(lidar::DetectLidarTarget(s, target, {}));
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<lidar::LidarDetection*> all;
      for (lidar::LidarDetection& d : detections) all.push_back(&d);
      const lidar::SpotEvidence spot = lidar::FitForLidarSpot(all, target.inner_radius);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (verbose)
        std::fprintf(stderr, "%s seed %d: spot %.2f +- %.2f mrad over %d poses%s\n", name.c_str(),
                     seed, 1000 * spot.half_angle, 1000 * spot.sigma, spot.poses,
                     spot.Shows() ? ", fitted for" : "");
      for (size_t i = 0; i < sampled->size(); ++i) {
        const sim::SampledPose& pose = (*sampled)[i];
        const lidar::LidarDetection& det = detections[i];
        ++total;
        if (!det.usable) {
          ++refused;
          if (verbose) {
            std::fprintf(stderr, "%s seed %d %s: %s\n", name.c_str(), seed, pose.id.c_str(),
                         det.verdict.c_str());
            for (const std::string& note : det.notes)
              std::fprintf(stderr, "    %s\n", note.c_str());
          }
          continue;
        }
        const Rigid3& T = pose.scene.boards[0].T_lidar_board;
        centre_mm.push_back(1000 * (det.centre - sim::BoardCentre(T)).norm());
        if (verbose && centre_mm.back() > 10.0)
          std::fprintf(stderr,
                       "%s seed %d %s: centre %.1f mm off, %d layers on the hole, %zu "
                       "border points, rms %.1f mm, free radius %.1f mm, range %.1f m, "
                       "1-sigma %.1f mm\n",
                       name.c_str(), seed, pose.id.c_str(), centre_mm.back(), det.layers_on_hole,
                       det.border.size(), 1000 * det.border_rms, 1000 * det.free_radius,
                       sim::BoardCentre(T).norm(), 1000 * std::sqrt(det.centre_covariance.trace()));
        if (std::getenv("RINGCAL_BENCH_DUMP") && centre_mm.back() > 10.0) {
          const Eigen::Vector3d c = sim::BoardCentre(T);
          std::fprintf(stderr, "  truth (%.3f %.3f %.3f) found (%.3f %.3f %.3f)\n", c.x(), c.y(),
                       c.z(), det.centre.x(), det.centre.y(), det.centre.z());
          Eigen::Vector3d uu, vv;
          const Eigen::Vector3d nt = sim::BoardNormal(T);
          lidar::PlaneBasis(nt, &uu, &vv);
          const Eigen::Vector3d e = det.centre - c;
          std::fprintf(stderr, "  err u %.1f v %.1f n %.1f mm, apparent r %.1f, cov_v %.1f mm\n",
                       1000 * e.dot(uu), 1000 * e.dot(vv), 1000 * e.dot(nt),
                       1000 * det.apparent_radius,
                       1000 * std::sqrt(vv.dot(det.centre_covariance * vv)));
          for (const auto& b : det.border) {
            const Eigen::Vector3d q = b.point - c;
            const double qu = q.dot(uu), qv = q.dot(vv);
            std::fprintf(stderr, "  border L%d S%d u %.1f v %.1f n %.1f rho-r %.1f res %.1f mm\n",
                         b.layer, b.scan, 1000 * qu, 1000 * qv, 1000 * q.dot(nt),
                         1000 * (std::hypot(qu, qv) - det.apparent_radius), 1000 * b.residual);
          }
          for (size_t l = 0; l < pose.beams_through_hole.size(); ++l)
            if (pose.beams_through_hole[l])
              std::fprintf(stderr, "  layer %zu: %d beams through\n", l,
                           pose.beams_through_hole[l]);
        }
        normal_deg.push_back(std::acos(std::clamp(det.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) *
                             180 / M_PI);
        centre_ratio.push_back(centre_mm.back() / 1000 /
                               std::sqrt(std::max(1e-18, det.centre_covariance.trace())));
        normal_bound.push_back(
            normal_deg.back() * M_PI / 180 /
            NormalBound(det.board_points, sim::BoardNormal(T), o.lidar.range_noise));
        normal_ratio.push_back(normal_deg.back() * M_PI / 180 /
                               std::sqrt(std::max(1e-18, det.normal_covariance.trace())));
      }
    }
    std::printf("%-12s %5d %6d %8.1f %8.2f %8.2f %9.3f %6.2f %6.2f %7.2f %9.1f %9.0f\n",
                name.c_str(), scans, total, 100.0 * (total - refused) / std::max(1, total),
                Percentile(centre_mm, 0.5), Percentile(centre_mm, 0.95),
                Percentile(normal_deg, 0.5), Percentile(centre_ratio, 0.5),
                Percentile(normal_ratio, 0.5), Percentile(normal_bound, 0.5),
                1000 * seconds / std::max(1, total), points / std::max(1, total * scans));
    std::fflush(stdout);
  }
  return 0;
}
