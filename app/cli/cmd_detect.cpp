// `ringcal detect DATASET [-o DETECTIONS.json]`: every pose's lidar circle and camera ring, with
// the verdicts, without solving.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/cli_app.h"
#include "cli/dataset_argument.h"
#include "cli/progress.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "pipeline/detections_json.h"

namespace ringcal::cli {

namespace {

struct DetectCommandOptions {
  std::string dataset, output = "detections.json", intrinsics;
  std::vector<std::string> sets;  // KEY=VALUE
};

int RunDetect(const DetectCommandOptions& c) {
  auto session = OpenDatasetArgument(c.dataset, c.intrinsics, c.sets);
  if (!session) return BadInput(session);
  if (const Status clash = CheckOutputs({c.output}, session->InputFiles()); !clash.ok())
    return BadInput(clash);
  if (const Status s = CheckWritable(c.output); !s.ok()) return BadInput(s);
  ProgressLine progress;
  session->Detect(nullptr, [&](const std::string& stage, double f) { progress.Update(stage, f); });
  progress.Done();
  const Status s = WriteFileAtomically(c.output, pipeline::DetectionsToJson(*session));
  if (!s.ok()) return BadInput(s);
  int usable = 0;
  std::printf("%-8s %-7s %-7s  %s\n", "pose", "lidar", "camera", "verdict");
  for (const pipeline::PoseState& p : session->poses()) {
    WarnUnreadScans(p.id, p.unread_scans);
    usable += p.Usable();
    std::printf("%-8s %-7s %-7s  %s\n", p.id.c_str(), p.lidar.usable ? "ok" : "-",
                p.camera.usable ? "ok" : "-", p.Verdict().c_str());
  }
  std::printf("%d of %zu poses usable; detections written to %s\n", usable, session->poses().size(),
              c.output.c_str());
  return kExitOk;
}

}  // namespace

void AddDetectCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<DetectCommandOptions>();
  CLI::App* cmd = app.add_subcommand("detect", "Detect the target in every pose, without solving");
  cmd->add_option("DATASET", o->dataset,
                  "Dataset folder, its dataset.yaml, or a workbench session (.ringcal): its "
                  "parameters and regions")
      ->required();
  cmd->add_option("-o,--output", o->output, "Detections file (JSON)")->capture_default_str();
  AddSetOption(cmd, &o->sets);
  cmd->add_option("--intrinsics", o->intrinsics, "Camera intrinsics file (OpenCV or ROS YAML)");
  cmd->callback([o, exit_code] { *exit_code = RunDetect(*o); });
}

}  // namespace ringcal::cli
