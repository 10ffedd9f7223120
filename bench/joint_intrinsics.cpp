// Calibration without an intrinsics file, as `ringcal calibrate` runs it (pipeline::Session):
// the intrinsics from the rings alone (two-focal), the default (joint: refined with the lidar's
// circles, or two-focal when the evidence does not support it), beside the same sets with the
// true intrinsics given, alone and refined jointly from them (paired). Over seeds of simulated
// rigs with the simulator's default camera and one with fx further from fy.
//   ringcal_bench_joint [SEEDS=20] [POSES=10] [SCANS=10] [FIRST_SEED=1]
// A third camera has a barrel distortion, for the joint refinement with k1, k2 (joint_distortion).
// RINGCAL_BENCH_VERBOSE=1 prints every seed; RINGCAL_BENCH_CAMERA=0, 1 or 2 runs that camera only.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "bench_stats.h"

#include "common/quiet_libraries.h"
#include "geometry/rotation.h"
#include "io/dataset.h"
#include "pipeline/session.h"
#include "sim/simulator.h"

using namespace ringcal;
using bench::Percentile;

namespace {

struct Case {
  const char* name;
  std::optional<IntrinsicsSource> model;  // nullopt: the default
  bool with_file;                         // the true intrinsics given
  int radial_terms = 0;                   // k1, k2 refined with the joint (joint_distortion)
};

struct Tally {
  std::vector<double> t_mm, r_deg, fx_pct, fy_pct, pp_px, seconds;
  std::vector<Eigen::Matrix<double, 6, 1>> errors, sigmas;
  std::vector<Eigen::Vector4d> k_errors, k_sigmas;
  std::vector<Eigen::Matrix<double, 1, 1>> k1_errors, k1_sigmas;  // with k1 estimated
  int failed = 0, joint_used = 0;
};

}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 10;
  const int scans = argc > 3 ? std::atoi(argv[3]) : 10;
  const int first_seed = argc > 4 ? std::atoi(argv[4]) : 1;
  const bool verbose = std::getenv("RINGCAL_BENCH_VERBOSE") != nullptr;
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("ringcal-bench-joint-" + std::to_string(getpid()));
  const Case cases[] = {{"true intrinsics given", IntrinsicsSource::kGiven, true},
                        {"given, refined jointly", IntrinsicsSource::kJoint, true},
                        {"two-focal (rings alone)", IntrinsicsSource::kTwoFocal, false},
                        {"default (joint)", std::nullopt, false},
                        {"joint with k1, k2", std::nullopt, false, 2}};
  constexpr int kCases = sizeof cases / sizeof cases[0];
  const char* only = std::getenv("RINGCAL_BENCH_CAMERA");
  for (int camera = 0; camera < 3; ++camera) {
    if (only && std::atoi(only) != camera) continue;
    sim::SimulationOptions base = sim::SimulationOptions::Default();
    if (camera == 1) {  // the camera of the report: fx and fy 3.8 % apart
      base.camera.fx = 820;
      base.camera.fy = 790;
      base.camera.cx = 322.5;
      base.camera.cy = 236;
    }
    if (camera == 2) {  // barrel, 2-4 px at the rings (RINGCAL_BENCH_K1 and _K2 for another)
      const char* k1 = std::getenv("RINGCAL_BENCH_K1");
      const char* k2 = std::getenv("RINGCAL_BENCH_K2");
      base.camera.distortion = {k1 ? std::atof(k1) : -0.2, k2 ? std::atof(k2) : 0.08, 0, 0};
    }
    const Intrinsics truth = base.camera;
    std::printf(
        "camera fx %.1f fy %.1f cx %.1f cy %.1f k1 %.2f k2 %.2f: %d seeds from %d x %d poses x %d "
        "scans\n",
        truth.fx, truth.fy, truth.cx, truth.cy, truth.distortion.empty() ? 0 : truth.distortion[0],
        truth.distortion.empty() ? 0 : truth.distortion[1], seeds, first_seed, poses, scans);
    Tally tally[kCases];
    std::vector<double> paired_t[2];  // given alone and given refined jointly, same seeds
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      sim::SimulationOptions o = base;
      o.seed = static_cast<uint64_t>(seed);
      o.poses = poses;
      o.scans_per_pose = scans;
      std::filesystem::remove_all(scratch);
      auto sim = sim::SimulateDataset(o, scratch, {}, {});
      if (!sim) return std::fprintf(stderr, "seed %d: %s\n", seed, sim.message().c_str()), 1;
      double given_t = NAN, given_joint_t = NAN;
      for (int c = 0; c < kCases; ++c) {
        // The joint refinement takes no file with distortion (the session refuses it).
        if (cases[c].with_file && cases[c].model == IntrinsicsSource::kJoint &&
            !truth.distortion.empty())
          continue;
        auto dataset = OpenDataset(scratch / "dataset.yaml");
        if (!dataset) return std::fprintf(stderr, "%s\n", dataset.message().c_str()), 1;
        if (!cases[c].with_file) dataset->camera.intrinsics.clear();
        pipeline::SessionOptions options;
        options.camera_model = cases[c].model;
        options.joint_radial_terms = cases[c].radial_terms;
        // The rings-only estimate is mostly refused as too uncertain (--max-sigma), which is
        // right; its error is still shown, for what the lidar adds.
        if (cases[c].model == IntrinsicsSource::kTwoFocal) options.solver.max_translation_sigma = 0;
        const auto t0 = std::chrono::steady_clock::now();
        auto session = pipeline::Session::FromDataset(*dataset, {}, options);
        if (!session) return std::fprintf(stderr, "%s\n", session.message().c_str()), 1;
        const auto out = session->Solve();
        Tally& t = tally[c];
        t.seconds.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (!out.result) {
          ++t.failed;
          std::fprintf(stderr, "seed %d %s: %s\n", seed, cases[c].name,
                       out.summary.message.c_str());
          continue;
        }
        const CalibrationResult& r = *out.result;
        t.joint_used += r.camera_model == IntrinsicsSource::kJoint;
        const Rigid3& T = r.T_camera_lidar;
        t.t_mm.push_back(1000 * TranslationDistance(T, o.T_camera_lidar));
        t.r_deg.push_back(RotationDistance(T, o.T_camera_lidar) * 180 / M_PI);
        if (c == 0) given_t = t.t_mm.back();
        if (c == 1) given_joint_t = t.t_mm.back();
        const Intrinsics& k = *r.intrinsics;
        t.fx_pct.push_back(100 * std::abs(k.fx - truth.fx) / truth.fx);
        t.fy_pct.push_back(100 * std::abs(k.fy - truth.fy) / truth.fy);
        t.pp_px.push_back(std::hypot(k.cx - truth.cx, k.cy - truth.cy));
        if (r.intrinsics_sigma) {
          t.k_errors.push_back(
              Eigen::Vector4d(k.fx - truth.fx, k.fy - truth.fy, k.cx - truth.cx, k.cy - truth.cy));
          t.k_sigmas.push_back(*r.intrinsics_sigma);
        }
        if (r.distortion_sigma && k.distortion.size() >= 2) {
          const double k1 = truth.distortion.empty() ? 0 : truth.distortion[0];
          t.k1_errors.push_back(Eigen::Matrix<double, 1, 1>(k.distortion[0] - k1));
          t.k1_sigmas.push_back(Eigen::Matrix<double, 1, 1>((*r.distortion_sigma)(0)));
        }
        if (verbose) {
          std::fprintf(stderr,
                       "seed %d %-24s %s: %6.2f mm %.3f deg  fx %.2f fy %.2f cx %.2f cy %.2f", seed,
                       cases[c].name, ToString(r.camera_model).c_str(), t.t_mm.back(),
                       t.r_deg.back(), k.fx, k.fy, k.cx, k.cy);
          if (r.intrinsics_sigma)
            std::fprintf(stderr, " (1-sigma %.2f %.2f %.2f %.2f)", (*r.intrinsics_sigma)(0),
                         (*r.intrinsics_sigma)(1), (*r.intrinsics_sigma)(2),
                         (*r.intrinsics_sigma)(3));
          if (k.distortion.size() >= 2)
            std::fprintf(stderr, " k1 %.4f k2 %.4f", k.distortion[0], k.distortion[1]);
          if (session->joint_estimate())  // the joint problem's own transform, for comparison
            std::fprintf(
                stderr, "  (joint's own T: %.2f mm %.3f deg; lidar scale %.2f)",
                1000 * TranslationDistance(session->joint_estimate()->T_camera_lidar,
                                           o.T_camera_lidar),
                RotationDistance(session->joint_estimate()->T_camera_lidar, o.T_camera_lidar) *
                    180 / M_PI,
                session->joint_estimate()->lidar_scale);
          std::fprintf(stderr, "\n");
        }
        if (!r.covariance) continue;
        Eigen::Matrix<double, 6, 1> e, sg;
        e.head<3>() = RotationVectorFromMatrix(o.T_camera_lidar.RotationMatrix().transpose() *
                                               T.RotationMatrix());
        e.tail<3>() = T.translation() - o.T_camera_lidar.translation();
        for (int i = 0; i < 6; ++i) sg(i) = std::sqrt((*r.covariance)(i, i));
        t.errors.push_back(e);
        t.sigmas.push_back(sg);
      }
      if (std::isfinite(given_t) && std::isfinite(given_joint_t)) {
        paired_t[0].push_back(given_t);
        paired_t[1].push_back(given_joint_t);
      }
    }
    for (int c = 0; c < kCases; ++c) {
      const Tally& t = tally[c];
      std::printf("  %-24s (%d not solved, joint used %d):\n", cases[c].name, t.failed,
                  t.joint_used);
      std::printf(
          "    translation mm: median %6.2f p90 %6.2f   rotation deg: median %.3f p90 %.3f\n",
          Percentile(t.t_mm, 0.5), Percentile(t.t_mm, 0.9), Percentile(t.r_deg, 0.5),
          Percentile(t.r_deg, 0.9));
      if (cases[c].model != IntrinsicsSource::kGiven)
        std::printf(
            "    fx err %%: median %.3f   fy err %%: median %.3f   pp err px: median %.2f\n",
            Percentile(t.fx_pct, 0.5), Percentile(t.fy_pct, 0.5), Percentile(t.pp_px, 0.5));
      if (!t.errors.empty()) {
        std::printf("    spread / mean 1-sigma, T (wx wy wz tx ty tz):");
        for (int i = 0; i < 6; ++i)
          std::printf(" %.2f", bench::SpreadOverSigma(t.errors, t.sigmas, i));
        std::printf("\n");
      }
      if (!t.k_errors.empty()) {
        std::printf("    spread / mean 1-sigma, intrinsics (fx fy cx cy):");
        for (int i = 0; i < 4; ++i)
          std::printf(" %.2f", bench::SpreadOverSigma(t.k_errors, t.k_sigmas, i));
        std::printf("\n");
      }
      if (!t.k1_errors.empty()) {
        std::vector<double> abs_err;
        for (const auto& e : t.k1_errors) abs_err.push_back(std::abs(e(0)));
        std::printf("    k1 err: median %.4f   spread / mean 1-sigma %.2f\n",
                    Percentile(abs_err, 0.5), bench::SpreadOverSigma(t.k1_errors, t.k1_sigmas, 0));
      }
      std::printf("    whole solve %.2f s a set (median)\n", Percentile(t.seconds, 0.5));
    }
    int worse = 0;
    std::vector<double> diff;
    for (size_t i = 0; i < paired_t[0].size(); ++i) {
      diff.push_back(paired_t[1][i] - paired_t[0][i]);
      worse += paired_t[1][i] > paired_t[0][i];
    }
    std::printf(
        "  paired, given refined jointly minus given alone: translation error median %+.2f mm, "
        "worse on %d of %zu sets\n",
        Percentile(diff, 0.5), worse, diff.size());
    std::fflush(stdout);
  }
  std::filesystem::remove_all(scratch);
  return 0;
}
