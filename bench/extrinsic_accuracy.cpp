// The whole calibration on simulated rigs: translation and rotation error of T_camera_lidar
// against the truth for the refinement, Arun alone and ICP; the reported 1-sigma against the
// spread over seeds; the time of the refinement from cached detections.
//   ringcal_bench_extrinsic [SEEDS=20] [POSES=8] [SCANS=10] [MISMATCHED_PAIRS=0]
// Environment: RINGCAL_BENCH_LIDAR, RINGCAL_BENCH_MOUNT, RINGCAL_BENCH_LENS
// (bench/rig_overrides.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_stats.h"
#include "rig_overrides.h"

#include "camera/camera_detector.h"
#include "common/quiet_libraries.h"
#include "extrinsic/calibrate.h"
#include "geometry/rotation.h"
#include "lidar/lidar_detector.h"
#include "lidar/lidar_spot.h"
#include "pipeline/ring_pair.h"
#include "sim/camera_sim.h"
#include "sim/lidar_presets.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"

using namespace ringcal;
using bench::Percentile;

namespace {
double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 8;
  const int scans = argc > 3 ? std::atoi(argv[3]) : 10;
  const int mismatched = argc > 4 ? std::atoi(argv[4]) : 0;
  const extrinsic::Method methods[] = {extrinsic::Method::kRefine, extrinsic::Method::kArun,
                                       extrinsic::Method::kIcp};
  std::vector<double> t_mm[3], r_deg[3];
  std::vector<Eigen::Matrix<double, 6, 1>> errors, sigmas;
  int flagged_right = 0, flagged_wrong = 0, not_possible = 0;
  double solve_seconds = 0, detect_seconds = 0;
  int solves = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    if (!bench::ApplyRigOverrides(&o)) return 1;
    o.seed = static_cast<uint64_t>(seed);
    o.poses = poses;
    o.faults.mismatched_pairs = mismatched;
    std::mt19937_64 rng(o.seed);
    auto sampled = sim::SamplePoses(o, rng);
    if (!sampled) return 1;
    const sim::CameraRenderer renderer(o.camera, o.render);
    std::vector<cv::Mat> images;
    for (const auto& pose : *sampled)
      images.push_back(renderer.Render(pose.scene, o.T_camera_lidar, rng));
    std::vector<extrinsic::PosePair> pairs;
    std::vector<bool> faulty;
    const auto t0 = std::chrono::steady_clock::now();
    // The lidar side of every pose, then the lidar's spot over them all, as a session does.
    std::vector<lidar::LidarDetection> lidars;
    for (const auto& pose : *sampled) {
      std::vector<Scan> s;
      for (int k = 0; k < scans; ++k) s.push_back(sim::SimulateScan(pose.scene, o.lidar, rng));
      lidars.push_back(lidar::DetectLidarTarget(s, TargetSpec{}));
    }
    std::vector<lidar::LidarDetection*> all;
    for (lidar::LidarDetection& l : lidars) all.push_back(&l);
    lidar::FitForLidarSpot(all, TargetSpec{}.inner_radius);
    for (size_t i = 0; i < sampled->size(); ++i) {
      const auto& pose = (*sampled)[i];
      const lidar::LidarDetection& l = lidars[i];
      const int image =
          pose.faults.swapped_with >= 0 ? pose.faults.swapped_with : static_cast<int>(i);
      const auto c = DetectCameraTarget(images[static_cast<size_t>(image)], o.camera, TargetSpec{});
      if (!l.usable || !c.usable) continue;
      pairs.push_back(pipeline::RingPair(pose.id, l, c, TargetSpec{}.inner_radius));
      faulty.push_back(pose.faults.swapped_with >= 0);
    }
    detect_seconds += Seconds(t0);
    for (int m = 0; m < 3; ++m) {
      extrinsic::CalibrateOptions options;
      options.method = methods[m];
      options.leave_one_out = false;
      const auto t1 = std::chrono::steady_clock::now();
      const auto summary = extrinsic::Calibrate(pairs, options);
      if (m == 0) solve_seconds += Seconds(t1), ++solves;
      if (summary.outcome != extrinsic::CalibrateSummary::Outcome::kOk) {
        if (m == 0)
          ++not_possible, std::fprintf(stderr, "seed %d: %s\n", seed, summary.message.c_str());
        continue;
      }
      const Rigid3& T = summary.T_camera_lidar;
      t_mm[m].push_back(1000 * TranslationDistance(T, o.T_camera_lidar));
      if (m == 0 && std::getenv("RINGCAL_BENCH_VERBOSE")) {
        int flagged = 0;
        for (const auto& v : summary.poses) flagged += !v.used;
        std::fprintf(stderr, "seed %d: %.1f mm %.3f deg, %d flagged\n", seed, t_mm[0].back(),
                     RotationDistance(T, o.T_camera_lidar) * 180 / M_PI, flagged);
      }
      r_deg[m].push_back(RotationDistance(T, o.T_camera_lidar) * 180 / M_PI);
      if (m != 0) continue;
      for (size_t k = 0; k < pairs.size(); ++k) {
        if (!summary.poses[k].used && faulty[k]) ++flagged_right;
        if (!summary.poses[k].used && !faulty[k]) ++flagged_wrong;
      }
      if (summary.covariance) {
        Eigen::Matrix<double, 6, 1> e, sg;
        e.head<3>() = RotationVectorFromMatrix(o.T_camera_lidar.RotationMatrix().transpose() *
                                               T.RotationMatrix());
        e.tail<3>() = T.translation() - o.T_camera_lidar.translation();
        for (int k = 0; k < 6; ++k) sg(k) = std::sqrt((*summary.covariance)(k, k));
        errors.push_back(e);
        sigmas.push_back(sg);
      }
    }
  }
  std::printf("%d seeds x %d poses x %d scans, %d mismatched pairs a seed\n", seeds, poses, scans,
              mismatched);
  for (int m = 0; m < 3; ++m)
    std::printf(
        "  %-6s translation mm: median %6.2f  p90 %6.2f   rotation deg: median %.3f  p90 %.3f\n",
        extrinsic::ToString(methods[m]).c_str(), Percentile(t_mm[m], 0.5), Percentile(t_mm[m], 0.9),
        Percentile(r_deg[m], 0.5), Percentile(r_deg[m], 0.9));
  std::printf("  not possible: %d; mismatched poses flagged: %d of %d; clean poses flagged: %d\n",
              not_possible, flagged_right, 2 * mismatched * seeds, flagged_wrong);
  if (!errors.empty()) {
    std::printf(
        "  1-sigma check per axis (wx wy wz tx ty tz): spread over seeds / mean reported sigma\n  "
        " ");
    for (int k = 0; k < 6; ++k) std::printf(" %.2f", bench::SpreadOverSigma(errors, sigmas, k));
    std::printf("\n");
  }
  std::printf("  detection %.0f ms per pose set; refinement from cached detections %.1f ms\n",
              1000 * detect_seconds / seeds, 1000 * solve_seconds / std::max(1, solves));
  return 0;
}
