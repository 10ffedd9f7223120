// The chessboard target on simulated rigs with truth: each seed writes a dataset as
// `ringcal simulate --target chessboard` does and calibrates it as `ringcal calibrate` does
// (pipeline::Session), for the VLP-16 and the paper's 4-layer lidar, each with the pinhole and
// the fisheye camera. Per rig: poses used, translation and rotation error against the truth
// (median, p90), and per axis the spread of the errors over the seeds against the mean reported
// 1-sigma.
//   ringcal_bench_sim_chessboard [SEEDS=20] [POSES=10] [SCANS=0] [FIRST_SEED=1]
// SCANS 0: 10 scans a pose on the paper's lidar (as the ring's benchmarks: its 4 layers see
// little of a board in one sweep), 1 on the others (as the real recording).
// Environment: RINGCAL_BENCH_RIGS=vlp16/pinhole,paper/fisheye,... (default all four);
// RINGCAL_BENCH_KEEP=SEED keeps that seed's datasets to look at; RINGCAL_BENCH_VERBOSE=1;
// RINGCAL_BENCH_FILE_ERROR=FX_PERCENT,CY_PX writes the camera file that far off the truth (fx and
// fy scaled, cy moved), as a file calibrated on another day would be; RINGCAL_BENCH_GIVEN=1 solves
// with the file as it is (`--camera-model given`), not tested on the corners.
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "common/quiet_libraries.h"
#include "extrinsic/matches.h"
#include "geometry/rotation.h"
#include "io/intrinsics_io.h"
#include "pipeline/board_pose.h"
#include "pipeline/session.h"
#include "rig_overrides.h"
#include "sim/lidar_presets.h"
#include "sim/simulator.h"

using namespace ringcal;
using bench::Percentile;

namespace {

struct Rig {
  std::string lidar, lens;
};

// The rig as `ringcal simulate --target chessboard --lidar L --lens fisheye` makes it, the
// fisheye on the roof rig of bench/rig_overrides.h (the camera 0.3 m under the lidar).
bool MakeRig(const Rig& rig, sim::SimulationOptions* o) {
  *o = sim::SimulationOptions::Default();
  auto lidar = sim::LidarPreset(rig.lidar);
  if (!lidar) return std::fprintf(stderr, "%s\n", lidar.message().c_str()), false;
  o->lidar = *lidar;
  if (rig.lens == "fisheye") {
    bench::UseFisheyeRoofRig(o);
  } else if (rig.lens != "pinhole") {
    return std::fprintf(stderr, "lens %s: pinhole or fisheye\n", rig.lens.c_str()), false;
  }
  o->UseChessboard(sim::SimulationOptions::RecordedChessboard());
  return true;
}

std::vector<Rig> Rigs() {
  const char* env = std::getenv("RINGCAL_BENCH_RIGS");
  std::vector<Rig> rigs;
  if (!env) {
    for (const char* l : {"vlp16", "paper"})
      for (const char* c : {"pinhole", "fisheye"}) rigs.push_back({l, c});
    return rigs;
  }
  std::stringstream s(env);
  std::string item;
  while (std::getline(s, item, ',')) {
    const size_t slash = item.find('/');
    rigs.push_back(
        {item.substr(0, slash), slash == std::string::npos ? "pinhole" : item.substr(slash + 1)});
  }
  return rigs;
}

// The dataset's camera file moved off the truth as RINGCAL_BENCH_FILE_ERROR says; false on error.
bool MoveCameraFile(const std::filesystem::path& folder) {
  const char* env = std::getenv("RINGCAL_BENCH_FILE_ERROR");
  if (!env) return true;
  double fx_percent = 0, cy_px = 0;
  if (std::sscanf(env, "%lf,%lf", &fx_percent, &cy_px) != 2)
    return std::fprintf(stderr, "RINGCAL_BENCH_FILE_ERROR: FX_PERCENT,CY_PX\n"), false;
  const std::filesystem::path file = folder / "camera.yaml";
  auto k = ReadIntrinsics(file);
  if (!k) return std::fprintf(stderr, "%s\n", k.message().c_str()), false;
  k->fx *= 1 + fx_percent / 100;
  k->fy *= 1 + fx_percent / 100;
  k->cy += cy_px;
  const Status written = WriteIntrinsicsOpenCv(*k, file);
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.message().c_str()), false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 10;
  const int scans_asked = argc > 3 ? std::atoi(argv[3]) : 0;
  const int first_seed = argc > 4 ? std::atoi(argv[4]) : 1;
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() /
                                        ("ringcal-bench-chessboard-" + std::to_string(getpid()));
  std::printf("%d seeds from %d x %d poses; chessboard 5x7 x 95 mm on 0.61 x 0.85 m\n", seeds,
              first_seed, poses);
  for (const Rig& rig : Rigs()) {
    const int scans = scans_asked > 0 ? scans_asked : rig.lidar == "paper" ? 10 : 1;
    std::vector<double> t_mm, r_deg, edge_mrad;
    std::vector<Eigen::Matrix<double, 6, 1>> errors, sigmas;
    int used = 0, offered = 0, failed = 0, refits = 0;
    std::vector<double> statistics;  // the camera file's test on the corners
    double seconds = 0;
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      sim::SimulationOptions o;
      if (!MakeRig(rig, &o)) return 1;
      o.seed = static_cast<uint64_t>(seed);
      o.poses = poses;
      o.scans_per_pose = scans;
      // RINGCAL_BENCH_KEEP=SEED keeps that seed's datasets, in /tmp/sim-chessboard-LIDAR-LENS.
      const char* keep = std::getenv("RINGCAL_BENCH_KEEP");
      const std::filesystem::path folder =
          keep && std::atoi(keep) == seed
              ? std::filesystem::path("/tmp") / ("sim-chessboard-" + rig.lidar + "-" + rig.lens)
              : scratch;
      std::filesystem::remove_all(folder);
      auto sim = sim::SimulateDataset(o, folder, {}, {});
      if (!sim) return std::fprintf(stderr, "seed %d: %s\n", seed, sim.message().c_str()), 1;
      if (!MoveCameraFile(folder)) return 1;
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<std::string> warnings;
      pipeline::SessionOptions options;
      if (std::getenv("RINGCAL_BENCH_GIVEN")) options.camera_model = IntrinsicsSource::kGiven;
      auto session = pipeline::Session::Open(folder / "dataset.yaml", {}, options, &warnings);
      if (!session) return std::fprintf(stderr, "%s\n", session.message().c_str()), 1;
      session->Detect();
      const auto out = session->Solve();
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (const auto& refit = session->corner_refit(); refit && refit->usable) {
        statistics.push_back(refit->statistic);
        refits += refit->StartRejected();
      }
      offered += poses;
      if (!out.result) {
        ++failed;
        std::fprintf(stderr, "%s seed %d: %s\n", rig.lidar.c_str(), seed,
                     out.summary.message.c_str());
        continue;
      }
      for (const PoseOutcome& p : out.result->poses) {
        used += p.used;
        if (!p.used && std::getenv("RINGCAL_BENCH_VERBOSE"))
          std::fprintf(stderr, "seed %d %s: %s\n", seed, p.id.c_str(), p.reason.c_str());
      }
      const Rigid3& T = out.result->T_camera_lidar;
      // The simulated spot as the solver sees it: how far out of the camera's outline the
      // lidar's board edges lie under the true transform (the recording's: 2.6 mrad).
      std::vector<extrinsic::PosePair> pairs;
      for (const pipeline::PoseState& p : session->poses())
        if (p.Usable()) pairs.push_back(pipeline::BoardPair(p));
      if (!pairs.empty())
        edge_mrad.push_back(1000 * extrinsic::EdgeOffset(pairs, o.T_camera_lidar));
      t_mm.push_back(1000 * TranslationDistance(T, o.T_camera_lidar));
      r_deg.push_back(RotationDistance(T, o.T_camera_lidar) * 180 / M_PI);
      if (std::getenv("RINGCAL_BENCH_VERBOSE"))
        std::fprintf(stderr, "%s/%s seed %d: %.2f mm %.3f deg\n", rig.lidar.c_str(),
                     rig.lens.c_str(), seed, t_mm.back(), r_deg.back());
      if (!out.result->covariance) continue;
      Eigen::Matrix<double, 6, 1> e, sg;
      e.head<3>() = RotationVectorFromMatrix(o.T_camera_lidar.RotationMatrix().transpose() *
                                             T.RotationMatrix());
      e.tail<3>() = T.translation() - o.T_camera_lidar.translation();
      for (int k = 0; k < 6; ++k) sg(k) = std::sqrt((*out.result->covariance)(k, k));
      errors.push_back(e);
      sigmas.push_back(sg);
    }
    std::printf("%s + %s, %d scans a pose: %d of %d poses used, %d seeds not solved\n",
                rig.lidar.c_str(), rig.lens.c_str(), scans, used, offered, failed);
    std::printf("  translation mm: median %6.2f  p90 %6.2f   rotation deg: median %.3f  p90 %.3f\n",
                Percentile(t_mm, 0.5), Percentile(t_mm, 0.9), Percentile(r_deg, 0.5),
                Percentile(r_deg, 0.9));
    if (!errors.empty()) {
      std::printf("  spread over seeds / mean reported 1-sigma (wx wy wz tx ty tz):");
      for (int k = 0; k < 6; ++k) std::printf(" %.2f", bench::SpreadOverSigma(errors, sigmas, k));
      std::printf("\n");
    }
    if (!edge_mrad.empty())
      std::printf("  board edges %.2f mrad of their range outside the camera's outline (median)\n",
                  bench::Percentile(edge_mrad, 0.5));
    if (!statistics.empty())
      std::printf("  camera file refitted on the corners in %d of %zu seeds (F median %.2f)\n",
                  refits, statistics.size(), Percentile(statistics, 0.5));
    std::printf("  detection and solve %.2f s a seed\n", seconds / seeds);
    std::fflush(stdout);
  }
  std::filesystem::remove_all(scratch);
  return 0;
}
