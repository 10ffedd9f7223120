// `ringcal study [--test 1|2|all] [--trials N] -o DIR`: the paper's Monte Carlo tests (section
// V.A) on simulated data: test 1 with the one-focal camera model, test 2 with two focal lengths.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/cli_app.h"
#include "cli/progress.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "sim/study_report.h"

namespace ringcal::cli {

namespace {

// The defaults are the study's own (sim::StudyOptions), the focal noise shown in percent.
struct StudyCommandOptions {
  std::string test = "all";
  int trials = sim::StudyOptions{}.trials;
  std::string out_dir;
  uint64_t seed = sim::StudyOptions{}.seed;
  std::vector<double> noise = sim::StudyOptions{}.noise_px;
  std::string intrinsics = "perturbed";
  double focal_noise_percent = 100 * sim::StudyOptions{}.focal_noise;
  double centre_noise_px = sim::StudyOptions{}.centre_noise_px;
};

int RunStudyCommand(const StudyCommandOptions& c) {
  sim::StudyOptions o;
  if (c.test == "1" || c.test == "2") o.tests = {std::stoi(c.test)};  // "all": the default, both
  o.trials = c.trials;
  o.noise_px = c.noise;
  o.seed = c.seed;
  for (sim::StudyIntrinsics i : {sim::StudyIntrinsics::kPerturbed, sim::StudyIntrinsics::kEstimated,
                                 sim::StudyIntrinsics::kJoint})
    if (sim::ToString(i) == c.intrinsics) o.intrinsics = i;  // one of them: CLI11 checks it
  o.focal_noise = c.focal_noise_percent / 100;
  o.centre_noise_px = c.centre_noise_px;
  std::string why;
  if (!o.Check(&why)) return BadInput(StatusCode::kBadValue, why);
  // Before the trials, not after them: a folder that cannot take the result fails at once.
  const Status folder = CheckNewFolder(c.out_dir);
  if (!folder) return BadInput(folder);
  ProgressLine progress;
  auto result = sim::RunStudy(
      o, [&](const std::string& stage, double fraction) { progress.Update(stage, fraction); });
  progress.Done();
  if (!result) return BadInput(result);
  const Status written = sim::WriteStudy(*result, c.out_dir);
  if (!written) return BadInput(written);
  std::cout << "study: " << o.trials << " trials x " << o.rig.poses << " poses, intrinsics "
            << sim::ToString(o.intrinsics) << ", " << result->rows.size() << " solves in "
            << result->seconds << " s\n"
            << sim::FormatStudyTable(sim::SummariseStudy(*result))
            << "written: " << (std::filesystem::path(c.out_dir) / "study.csv").string() << ", "
            << "summary.json, study.png\n";
  return kExitOk;
}

}  // namespace

void AddStudyCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<StudyCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study",
      "Monte Carlo study of the paper (V.A): extrinsic errors against image noise, with the "
      "one-focal (test 1) and the two-focal (test 2) camera model");
  cmd->add_option("--test", o->test, "1 (one-focal), 2 (two-focal) or all")
      ->check(CLI::IsMember({"1", "2", "all"}))
      ->capture_default_str();
  cmd->add_option("--trials", o->trials, "Trials per test and noise level (the paper's 50)")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->out_dir,
                  "Folder to create (must not exist, or be empty): study.csv, summary.json, "
                  "study.png")
      ->required();
  cmd->add_option("--seed", o->seed, "Random seed; the same seed gives the same numbers")
      ->capture_default_str();
  cmd->add_option("--noise", o->noise,
                  "Image noise levels sigma_b, pixels, comma-separated (the paper's 1,2,3)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--intrinsics", o->intrinsics,
                  "perturbed (the paper: true intrinsics with noise), estimated (from the noisy "
                  "contours, under the test's model) or joint (estimated, and beside the "
                  "refinement a 'joint' row: the intrinsics refined with the lidar's circles)")
      ->check(CLI::IsMember({"perturbed", "estimated", "joint"}))
      ->capture_default_str();
  cmd->add_option("--focal-noise", o->focal_noise_percent,
                  "perturbed: 1-sigma of fx and fy, percent")
      ->capture_default_str();
  cmd->add_option("--centre-noise", o->centre_noise_px,
                  "perturbed: 1-sigma of the principal point, pixels")
      ->capture_default_str();
  cmd->callback([o, exit_code] { *exit_code = RunStudyCommand(*o); });
}

}  // namespace ringcal::cli
