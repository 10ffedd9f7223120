// Which ellipse fit the product's ring needs, on the ring detector's own edge points: the fit
// the detector ships (geometric, Huber 1 px, no bias correction), the same points fitted with
// Box's bias correction, and with the correction and the halfway blend to the penalised fit on
// partial arcs (EllipseFitOptions' defaults, which the study and the ellipse benchmark use).
// Simulated images with the given intrinsics, some rings partly hidden; the session detects them.
// For each fit: the closed-form circle (eqs. 10-11 from the ellipses) and the circle the product
// uses (refined on the edge points from it) against the truth, and the transform solved from
// each (the session's pairs and solver options).
//   ringcal_bench_ring_fits [SEEDS=20] [POSES=10] [OCCLUDED=3] [FIRST_SEED=1]
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_stats.h"

#include "camera/ellipse_fit.h"
#include "common/quiet_libraries.h"
#include "extrinsic/calibrate.h"
#include "io/dataset.h"
#include "pipeline/ring_pair.h"
#include "pipeline/session.h"
#include "sim/simulator.h"

using namespace ringcal;
using bench::Percentile;

namespace {

struct Fit {
  const char* name;
  std::optional<EllipseFitOptions> options;  // nullopt: the detector's own ellipses
};

struct Tally {
  std::vector<double> closed_mm, refined_mm, refined_deg, t_mm, r_deg;
};

}  // namespace

int main(int argc, char** argv) {
  QuietThirdPartyLogging();
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int poses = argc > 2 ? std::atoi(argv[2]) : 10;
  const int occluded = argc > 3 ? std::atoi(argv[3]) : 3;
  const int first_seed = argc > 4 ? std::atoi(argv[4]) : 1;
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("ringcal-bench-fits-" + std::to_string(getpid()));
  EllipseFitOptions box;
  box.penalise_partial_arcs = false;
  const Fit fits[] = {{"detector's (Huber 1 px)", std::nullopt},
                      {"Box's correction", box},
                      {"correction + blend", EllipseFitOptions{}}};
  constexpr int kFits = sizeof fits / sizeof fits[0];
  Tally tally[kFits];
  int rings = 0, refused = 0;
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    sim::SimulationOptions o = sim::SimulationOptions::Default();
    o.seed = static_cast<uint64_t>(seed);
    o.poses = poses;
    o.scans_per_pose = 3;
    o.faults.occluded = occluded;
    std::filesystem::remove_all(scratch);
    auto sim = sim::SimulateDataset(o, scratch, {}, {});
    if (!sim) return std::fprintf(stderr, "seed %d: %s\n", seed, sim.message().c_str()), 1;
    const auto truth = nlohmann::json::parse(std::ifstream(scratch / "truth_poses.json"));
    auto dataset = OpenDataset(scratch / "dataset.yaml");
    if (!dataset) return std::fprintf(stderr, "%s\n", dataset.message().c_str()), 1;
    auto session = pipeline::Session::FromDataset(*dataset, {}, {});
    if (!session) return std::fprintf(stderr, "%s\n", session.message().c_str()), 1;
    session->Detect();
    std::vector<extrinsic::PosePair> pairs[kFits];
    for (size_t i = 0; i < session->poses().size(); ++i) {
      const pipeline::PoseState& p = session->poses()[i];
      if (!p.Usable()) {
        ++refused;
        continue;
      }
      ++rings;
      const auto& t = truth["poses"][i];
      const Eigen::Vector3d centre(t["centre_camera"][0], t["centre_camera"][1],
                                   t["centre_camera"][2]);
      const Eigen::Vector3d normal(t["normal_camera"][0], t["normal_camera"][1],
                                   t["normal_camera"][2]);
      for (int f = 0; f < kFits; ++f) {
        CameraDetection d = p.camera;
        if (fits[f].options) {
          const auto outer = FitEllipseGeometric(d.outer_ideal, d.outer, *fits[f].options);
          const auto inner = FitEllipseGeometric(d.inner_ideal, d.inner, *fits[f].options);
          if (!outer || !inner) continue;
          d.outer = *outer;
          d.inner = *inner;
        }
        EstimateCameraPose(session->intrinsics(), dataset->target, &d);
        if (!d.usable) continue;
        Tally& tl = tally[f];
        tl.closed_mm.push_back(1000 * (d.closed_form.centre - centre).norm());
        tl.refined_mm.push_back(1000 * (d.centre - centre).norm());
        tl.refined_deg.push_back(std::acos(std::min(1.0, std::abs(d.normal.dot(normal)))) * 180 /
                                 M_PI);
        pairs[f].push_back(pipeline::RingPair(p.id, p.lidar, d, dataset->target.inner_radius));
      }
    }
    for (int f = 0; f < kFits; ++f) {
      const extrinsic::CalibrateSummary s =
          extrinsic::Calibrate(pairs[f], session->options().solver, nullptr, {});
      if (s.outcome != extrinsic::CalibrateSummary::Outcome::kOk) continue;
      tally[f].t_mm.push_back(1000 * TranslationDistance(s.T_camera_lidar, o.T_camera_lidar));
      tally[f].r_deg.push_back(RotationDistance(s.T_camera_lidar, o.T_camera_lidar) * 180 / M_PI);
    }
  }
  std::filesystem::remove_all(scratch);
  std::printf(
      "%d seeds from %d x %d poses (%d rings partly hidden a set): %d rings used, %d poses "
      "refused by the detectors\n",
      seeds, first_seed, poses, occluded, rings, refused);
  std::printf("%-26s %22s %22s %14s %20s\n", "fit", "closed form mm med/p95", "refined mm med/p95",
              "normal deg med", "transform mm / deg");
  for (int f = 0; f < kFits; ++f) {
    const Tally& t = tally[f];
    std::printf("%-26s %10.2f %10.2f %10.2f %10.2f %14.3f %10.2f %8.3f\n", fits[f].name,
                Percentile(t.closed_mm, 0.5), Percentile(t.closed_mm, 0.95),
                Percentile(t.refined_mm, 0.5), Percentile(t.refined_mm, 0.95),
                Percentile(t.refined_deg, 0.5), Percentile(t.t_mm, 0.5), Percentile(t.r_deg, 0.5));
  }
  return 0;
}
