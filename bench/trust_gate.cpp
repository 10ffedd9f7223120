// The trust gate as `ringcal calibrate` runs it (pipeline::Session, the poses not chosen rejected
// as --reject does): simulated sets of n = 4..12 poses of which k = 0..n/2 are mismatched pairs
// (the image of another pose), over seeds. A run may exit 0 (a result) only when its translation
// error is within 3 times its reported 1-sigma norm and 30 mm; otherwise it must refuse (exit 3).
// Per (n, k): how often it refused, how often it returned a result it should not have, and the
// error of the results it returned.
//   ringcal_bench_trust [SEEDS=20] [SCANS=3] [FIRST_SEED=1] [MAX_SIGMA_MM=the default, 10]
// RINGCAL_BENCH_VERBOSE=1 prints every run that returned a wrong result, and why each clean set
// was refused.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "bench_stats.h"

#include "common/quiet_libraries.h"
#include "geometry/rotation.h"
#include "io/dataset.h"
#include "io/result.h"
#include "pipeline/session.h"
#include "sim/simulator.h"

using namespace ringcal;
using bench::Percentile;

namespace {

// The bar for a result that may be presented: within 3 of its own 1-sigma norms and 30 mm.
constexpr double kMaxSigmas = 3.0;
constexpr double kMaxErrorMm = 30.0;
// Each seed's dataset: enough good and mismatched poses for every (n, k).
constexpr int kGoodPoses = 12;
constexpr int kMismatchedSimPairs = 3;  // the simulator exchanges images in pairs: 6 poses

struct Cell {
  int runs = 0, refused = 0, wrong = 0;
  std::vector<double> error_mm, sigma_mm;
};

// Every result's error and 1-sigma per axis of T (wx wy wz tx ty tz), for the spread over sigma.
struct Honesty {
  std::vector<Eigen::Matrix<double, 6, 1>> errors, sigmas;
};

}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int scans = argc > 2 ? std::atoi(argv[2]) : 3;
  const int first_seed = argc > 3 ? std::atoi(argv[3]) : 1;
  pipeline::SessionOptions options;
  if (argc > 4) options.solver.max_translation_sigma = std::atof(argv[4]) / 1000;
  const bool verbose = std::getenv("RINGCAL_BENCH_VERBOSE") != nullptr;
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("ringcal-bench-trust-" + std::to_string(getpid()));
  std::map<std::pair<int, int>, Cell> cells;
  Honesty honesty[2];  // sets of up to 7 poses, and of 8 or more
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    o.seed = static_cast<uint64_t>(seed);
    o.poses = kGoodPoses + 2 * kMismatchedSimPairs;
    o.scans_per_pose = scans;
    o.faults.mismatched_pairs = kMismatchedSimPairs;
    std::filesystem::remove_all(scratch);
    auto sim = sim::SimulateDataset(o, scratch, {}, {});
    if (!sim) return std::fprintf(stderr, "seed %d: %s\n", seed, sim.message().c_str()), 1;
    auto truth = ReadResult(sim->ground_truth);
    if (!truth) return std::fprintf(stderr, "%s\n", truth.message().c_str()), 1;
    std::vector<std::string> good, bad;
    for (const PoseOutcome& p : truth->poses)
      (p.reason.find("mismatched") != std::string::npos ? bad : good).push_back(p.id);
    auto session = pipeline::Session::Open(sim->dataset, {}, options, nullptr);
    if (!session) return std::fprintf(stderr, "%s\n", session.message().c_str()), 1;
    std::mt19937 rng(static_cast<unsigned>(seed));
    for (int n = 4; n <= 12; ++n) {
      for (int k = 0; k <= n / 2; ++k) {
        std::shuffle(good.begin(), good.end(), rng);
        std::shuffle(bad.begin(), bad.end(), rng);
        std::set<std::string> in(good.begin(), good.begin() + (n - k));
        in.insert(bad.begin(), bad.begin() + k);
        for (const PoseOutcome& p : truth->poses) {
          session->Accept(p.id);
          if (!in.count(p.id)) session->Reject(p.id);
        }
        const auto out = session->Solve();
        Cell& c = cells[{n, k}];
        ++c.runs;
        if (!out.result) {
          ++c.refused;
          if (verbose && k == 0)
            std::fprintf(stderr, "seed %d n %d k 0 refused: %s\n", seed, n,
                         out.summary.message.c_str());
          continue;
        }
        const CalibrationResult& r = *out.result;
        const double e = 1000 * TranslationDistance(r.T_camera_lidar, truth->T_camera_lidar);
        const double s =
            r.covariance ? 1000 * std::sqrt(r.covariance->bottomRightCorner<3, 3>().trace()) : 0;
        c.error_mm.push_back(e);
        c.sigma_mm.push_back(s);
        const bool wrong = e > kMaxErrorMm || e > kMaxSigmas * s;
        c.wrong += wrong;
        if (r.covariance && k == 0) {
          Eigen::Matrix<double, 6, 1> err, sg;
          err.head<3>() =
              RotationVectorFromMatrix(truth->T_camera_lidar.RotationMatrix().transpose() *
                                       r.T_camera_lidar.RotationMatrix());
          err.tail<3>() = r.T_camera_lidar.translation() - truth->T_camera_lidar.translation();
          for (int i = 0; i < 6; ++i) sg(i) = std::sqrt((*r.covariance)(i, i));
          honesty[n >= 8].errors.push_back(err);
          honesty[n >= 8].sigmas.push_back(sg);
        }
        if (wrong && verbose)
          std::fprintf(stderr, "seed %d n %d k %d: error %.1f mm, 1-sigma norm %.1f mm\n", seed, n,
                       k, e, s);
      }
    }
    std::fprintf(stderr, "seed %d done\n", seed);
  }
  std::filesystem::remove_all(scratch);
  std::printf(
      "%d seeds from %d, %d scans a pose, --max-sigma %.1f mm; exit 0 must be within %.0f sigma "
      "and %.0f mm\n",
      seeds, first_seed, scans, 1000 * options.solver.max_translation_sigma, kMaxSigmas,
      kMaxErrorMm);
  std::printf(" n  k  runs  exit3%%  wrong  err median  err p90  sigma median [mm]\n");
  int wrong = 0, runs = 0;
  std::vector<double> all_err;
  for (const auto& [nk, c] : cells) {
    std::printf("%2d %2d  %4d  %5.1f  %5d  %10.2f  %7.2f  %12.2f\n", nk.first, nk.second, c.runs,
                100.0 * c.refused / c.runs, c.wrong, Percentile(c.error_mm, 0.5),
                Percentile(c.error_mm, 0.9), Percentile(c.sigma_mm, 0.5));
    wrong += c.wrong;
    runs += c.runs;
    all_err.insert(all_err.end(), c.error_mm.begin(), c.error_mm.end());
  }
  std::printf(
      "all: %d runs, %zu results, %d wrong results; error of the results median %.2f mm, "
      "p90 %.2f, p99 %.2f, max %.2f\n",
      runs, all_err.size(), wrong, Percentile(all_err, 0.5), Percentile(all_err, 0.9),
      Percentile(all_err, 0.99), Percentile(all_err, 1.0));
  for (int h = 0; h < 2; ++h) {
    std::printf("clean sets of %s poses: spread / mean 1-sigma (wx wy wz tx ty tz):",
                h ? "8-12" : "4-7");
    for (int i = 0; i < 6; ++i)
      std::printf(" %.2f", bench::SpreadOverSigma(honesty[h].errors, honesty[h].sigmas, i));
    std::printf("\n");
  }
  return 0;
}
