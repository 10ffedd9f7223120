// The accuracy statement and the next-pose hint as `ringcal calibrate` gives them
// (pipeline::Session, the poses not chosen rejected as --reject does), against the truth of
// simulated rigs:
//  1. The leave-one-out prediction error (mm, px) against the error the result really makes on
//     poses it never saw: fresh poses of the same rig, their detected lidar circle carried into
//     the camera with the result against the camera's detected circle. Also, for information, the
//     result's own misplacement of those circles (the estimated against the true transform).
//  2. The 1-sigma at 5-50 m (px in the image, cm across a camera ray) against the estimated
//     transform's true misplacement at the same points, RMS over seeds.
//  3. The next-pose hint: from a set of few poses, the suggested board is placed in the same rig
//     and added; against a fresh pose drawn at random. A trial is won when the suggested pose
//     shrinks the worst 1-sigma axis (the one the hint named) more.
//   ringcal_bench_accuracy [SEEDS=20] [SCANS=3] [FIRST_SEED=1]
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "bench_stats.h"

#include "camera/projection.h"
#include "common/quiet_libraries.h"
#include "io/result.h"
#include "pipeline/session.h"
#include "sim/pose_sampler.h"
#include "sim/simulator.h"

using namespace ringcal;
using bench::Percentile;

namespace {

// Each seed: a set of kSetPoses poses for 1 and 2, sets of kFewPoses for 3, and fresh poses.
constexpr int kSetPoses = 8, kFewPoses = 5, kPoses = 30;
constexpr int kRandomDraws = 3;  // random fresh poses each suggested one is compared with
pipeline::Session::SolveOutcome SolveWith(pipeline::Session* s, const std::set<std::string>& in) {
  for (const pipeline::PoseState& p : s->poses()) {
    s->Accept(p.id);
    if (!in.count(p.id)) s->Reject(p.id);
  }
  return s->Solve();
}

// A solve's translation 1-sigma: kept, or refused as too uncertain (which has one); none when
// the poses disagreed or it failed.
std::optional<Eigen::Vector3d> TranslationSigma(const pipeline::Session::SolveOutcome& out) {
  using Outcome = extrinsic::CalibrateSummary::Outcome;
  const Outcome o = out.summary.outcome;
  if ((o != Outcome::kOk && o != Outcome::kTooUncertain) || !out.summary.covariance)
    return std::nullopt;
  return out.summary.covariance->diagonal().tail<3>().cwiseSqrt().eval();
}

}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int scans = argc > 2 ? std::atoi(argv[2]) : 3;
  const int first_seed = argc > 3 ? std::atoi(argv[3]) : 1;
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() /
                                        ("ringcal-bench-accuracy-" + std::to_string(getpid()));
  const std::filesystem::path scratch_hint = scratch.string() + "-hint";
  std::vector<double> loo_mm, fresh_mm, loo_px, fresh_px, board_mm, ratio_mm, ratio_px;
  double said_px2[4] = {}, true_px2[4] = {}, said_ray2[4] = {}, true_ray2[4] = {};
  int ranges_n = 0;
  int trials = 0, wins = 0, no_hint = 0, unplaceable = 0, base_refused = 0;
  std::vector<double> predicted_gain, gain_hint, gain_random;
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    o.seed = static_cast<uint64_t>(seed);
    o.poses = kPoses;
    o.scans_per_pose = scans;
    std::filesystem::remove_all(scratch);
    auto sim = sim::SimulateDataset(o, scratch, {}, {});
    if (!sim) return std::fprintf(stderr, "seed %d: %s\n", seed, sim.message().c_str()), 1;
    auto truth = ReadResult(sim->ground_truth);
    if (!truth) return std::fprintf(stderr, "%s\n", truth.message().c_str()), 1;
    auto session = pipeline::Session::Open(sim->dataset, {}, {}, nullptr);
    if (!session || !session->Detect())
      return std::fprintf(stderr, "seed %d: cannot open or detect\n", seed), 1;
    const Intrinsics k = session->intrinsics();
    const Rigid3 Ttrue = truth->T_camera_lidar;
    std::vector<std::string> ids;
    for (const pipeline::PoseState& p : session->poses())
      if (p.Usable()) ids.push_back(p.id);
    if (ids.size() < kSetPoses + 2 * kFewPoses + kRandomDraws + 1) continue;

    // 1 and 2: the first kSetPoses usable poses; the fresh poses are those after the few-pose sets.
    const std::set<std::string> set(ids.begin(), ids.begin() + kSetPoses);
    const std::vector<std::string> fresh(ids.begin() + kSetPoses + 2 * kFewPoses, ids.end());
    if (const auto out = SolveWith(&*session, set); out.result && out.result->accuracy) {
      const CalibrationResult& r = *out.result;
      double e2 = 0, p2 = 0, b2 = 0;
      for (const pipeline::PoseState& p : session->poses()) {
        if (std::find(fresh.begin(), fresh.end(), p.id) == fresh.end()) continue;
        const Eigen::Vector3d predicted = r.T_camera_lidar * p.lidar.centre;
        e2 += (predicted - p.camera.centre).squaredNorm();
        p2 += (ProjectPoint(k, predicted) - ProjectPoint(k, p.camera.centre)).squaredNorm();
        b2 += (predicted - Ttrue * p.lidar.centre).squaredNorm();
      }
      const double n = static_cast<double>(fresh.size());
      const extrinsic::Accuracy& a = *r.accuracy;
      loo_mm.push_back(1000 * a.prediction_rms);
      loo_px.push_back(a.prediction_px_rms);
      fresh_mm.push_back(1000 * std::sqrt(e2 / n));
      fresh_px.push_back(std::sqrt(p2 / n));
      board_mm.push_back(1000 * std::sqrt(b2 / n));
      ratio_mm.push_back(loo_mm.back() / fresh_mm.back());
      ratio_px.push_back(loo_px.back() / fresh_px.back());
      // 2: the true misplacement over the same field of view grid the statement averages over.
      if (a.ranges.size() == 4) {
        ++ranges_n;
        std::vector<Eigen::Vector2d> pixels;
        for (int i = 0; i < 5; ++i)
          for (int j = 0; j < 5; ++j)
            pixels.emplace_back((0.1 + 0.2 * i) * k.image_width, (0.1 + 0.2 * j) * k.image_height);
        const std::vector<Eigen::Vector3d> rays = PixelRays(k, pixels);
        for (int g = 0; g < 4; ++g) {
          double px2 = 0, m2 = 0;
          for (const Eigen::Vector3d& d : rays) {
            const Eigen::Vector3d p = a.ranges[g].range * d;
            const Eigen::Vector3d q = Ttrue.Inverse() * p;  // the lidar point truly there
            px2 += (ProjectPoint(k, r.T_camera_lidar * q) - ProjectPoint(k, p)).squaredNorm();
            const Eigen::Vector3d u = Ttrue.Inverse().rotation() * d;  // the ray, lidar frame
            const Eigen::Vector3d off = r.T_camera_lidar.Inverse() * p - q;
            m2 += (off - off.dot(u) * u).squaredNorm();
          }
          true_px2[g] += px2 / rays.size();
          true_ray2[g] += m2 / rays.size();
          said_px2[g] += a.ranges[g].image_px * a.ranges[g].image_px;
          said_ray2[g] += a.ranges[g].ray_m * a.ranges[g].ray_m;
        }
      }
    }

    // 3: two sets of few poses each; the suggested board placed in the same rig (the simulator
    // adds it after the random poses, which stay as they were), against random fresh poses.
    std::mt19937 rng(static_cast<unsigned>(seed));
    for (int part = 0; part < 2; ++part) {
      const auto begin = ids.begin() + kSetPoses + part * kFewPoses;
      const std::set<std::string> few(begin, begin + kFewPoses);
      const auto base = SolveWith(&*session, few);
      const auto base_sigma = TranslationSigma(base);
      if (!base_sigma || !base.summary.next_pose) {
        ++no_hint;
        continue;
      }
      base_refused += !base.result;
      const extrinsic::NextPoseHint& h = *base.summary.next_pose;
      sim::SimulationOptions with = o;
      // The hint's pitch tips the face up; PlaceBoard's tips it down.
      with.placed_boards = {sim::PlaceBoard(h.centre, h.yaw, -h.pitch, 0)};
      std::filesystem::remove_all(scratch_hint);
      auto sim_hint = sim::SimulateDataset(with, scratch_hint, {}, {});
      if (!sim_hint) {
        std::fprintf(stderr, "seed %d: the suggested board: %s\n", seed,
                     sim_hint.message().c_str());
        ++unplaceable;
        continue;
      }
      auto hinted_session = pipeline::Session::Open(sim_hint->dataset, {}, {}, nullptr);
      if (!hinted_session) return std::fprintf(stderr, "%s\n", hinted_session.message().c_str()), 1;
      const double before = (*base_sigma)(h.axis);
      auto after = [&](const std::string& id) {
        std::set<std::string> in = few;
        in.insert(id);
        const auto sigma = TranslationSigma(SolveWith(&*hinted_session, in));
        return sigma ? (*sigma)(h.axis) : before;  // the poses disagreed: no gain
      };
      const std::string added = hinted_session->poses().back().id;
      const double hinted = after(added);
      predicted_gain.push_back(1 - h.sigma_after / h.sigma_now);
      for (int d = 0; d < kRandomDraws; ++d) {
        const std::string& other =
            fresh[std::uniform_int_distribution<size_t>(0, fresh.size() - 1)(rng)];
        const double random = after(other);
        ++trials;
        wins += hinted < random;
        gain_hint.push_back(1 - hinted / before);
        gain_random.push_back(1 - random / before);
      }
    }
    std::fprintf(stderr, "seed %d done\n", seed);
  }
  std::filesystem::remove_all(scratch);
  std::filesystem::remove_all(scratch_hint);
  std::printf("%d seeds from %d, %d scans a pose\n", seeds, first_seed, scans);
  std::printf(
      "1. leave-one-out prediction over %d poses against fresh poses (%zu sets):\n"
      "   mm: loo median %.2f, fresh median %.2f, per-set ratio median %.2f (p10 %.2f, p90 "
      "%.2f)\n"
      "   px: loo median %.3f, fresh median %.3f, per-set ratio median %.2f (p10 %.2f, p90 "
      "%.2f)\n"
      "   the result's own misplacement of the fresh circles (truth): median %.2f mm\n",
      kSetPoses, loo_mm.size(), Percentile(loo_mm, 0.5), Percentile(fresh_mm, 0.5),
      Percentile(ratio_mm, 0.5), Percentile(ratio_mm, 0.1), Percentile(ratio_mm, 0.9),
      Percentile(loo_px, 0.5), Percentile(fresh_px, 0.5), Percentile(ratio_px, 0.5),
      Percentile(ratio_px, 0.1), Percentile(ratio_px, 0.9), Percentile(board_mm, 0.5));
  std::printf("2. 1-sigma at range against the true misplacement, RMS over %d sets:\n", ranges_n);
  for (int g = 0; g < 4; ++g)
    std::printf(
        "   %2.0f m: image said %.3f px, true %.3f px (ratio %.2f); ray said %.2f cm, "
        "true %.2f cm (ratio %.2f)\n",
        extrinsic::kAccuracyRanges[g], std::sqrt(said_px2[g] / ranges_n),
        std::sqrt(true_px2[g] / ranges_n), std::sqrt(true_px2[g] / said_px2[g]),
        100 * std::sqrt(said_ray2[g] / ranges_n), 100 * std::sqrt(true_ray2[g] / ranges_n),
        std::sqrt(true_ray2[g] / said_ray2[g]));
  std::printf(
      "3. next pose from %d poses: %d trials, the suggested pose shrank the worst axis more in "
      "%d (%.1f %%); %d sets too uncertain to use (refused, with the hint), %d without a hint, %d "
      "suggestions the simulator could not place\n"
      "   worst-axis 1-sigma shrunk by: suggested median %.1f %% (predicted %.1f %%), random "
      "median %.1f %%\n",
      kFewPoses, trials, wins, trials ? 100.0 * wins / trials : 0.0, base_refused, no_hint,
      unplaceable, 100 * Percentile(gain_hint, 0.5), 100 * Percentile(predicted_gain, 0.5),
      100 * Percentile(gain_random, 0.5));
  return 0;
}
