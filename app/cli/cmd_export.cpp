// `ringcal export RESULT --export FORMAT:FILE ...`: writes the transform for other stacks.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/cli_app.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "io/exports.h"

namespace ringcal::cli {

namespace {

struct ExportCommandOptions {
  std::string result;
  std::vector<std::string> exports;
  std::string print;
  ExportOptions frames;
};

int RunExport(const ExportCommandOptions& o) {
  if (o.exports.empty() && o.print.empty())
    return BadInput(StatusCode::kBadValue,
                    "nothing to do: give --export FORMAT:FILE or --print FORMAT");
  std::string why;
  StatusCode code = StatusCode::kBadValue;
  if (!o.frames.Check(&why, &code)) return BadInput(code, why);
  std::vector<ExportRequest> requests;
  for (const std::string& spec : o.exports) {
    auto request = ParseExportRequest(spec);
    if (!request) return BadInput(request);
    requests.push_back(*request);
  }
  std::optional<ExportFormat> print;
  if (!o.print.empty()) {
    print = ExportFormatFromString(o.print);
    if (!print) return BadInput(StatusCode::kBadValue, "--print: unknown format '" + o.print + "'");
  }
  auto result = ReadResult(o.result);
  if (!result) return BadInput(result);
  std::vector<std::filesystem::path> outputs;
  for (const ExportRequest& r : requests) outputs.push_back(r.path);
  if (const Status clash = CheckOutputs(outputs, {o.result}); !clash.ok()) return BadInput(clash);
  StagedFiles files;  // every export whole, then all renamed into place: none on a failure
  for (const ExportRequest& r : requests) {
    auto text = ExportToText(r.format, *result, o.frames);
    if (!text) return BadInput(text.code(), FileError(r.path, "not written: " + text.message()));
    if (const Status s = files.Add(r.path, *text); !s.ok()) return BadInput(s);
  }
  if (const Status s = files.Commit(); !s.ok()) return BadInput(s);
  for (const ExportRequest& r : requests)
    std::cerr << "ringcal: wrote " << ToString(r.format) << " to " << r.path.string() << "\n";
  if (print) {
    auto text = ExportToText(*print, *result, o.frames);
    if (!text) return BadInput(text);
    std::cout << *text;
  }
  return kExitOk;
}

}  // namespace

void AddExportCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ExportCommandOptions>();
  std::string formats;
  for (ExportFormat f : AllExportFormats())
    formats += "\n  " + ToString(f) + ": " + DescribeExport(f);
  CLI::App* cmd = app.add_subcommand("export", "Write a result's transform in other formats");
  cmd->footer("Formats:" + formats);
  cmd->add_option("RESULT", o->result, "Result file (.json or .yaml)")->required();
  cmd->add_option("--export", o->exports, "FORMAT:FILE, repeatable");
  cmd->add_option("--print", o->print, "Print one format on standard output");
  cmd->add_option("--camera-frame", o->frames.camera_frame, "Camera (optical) frame name")
      ->capture_default_str();
  cmd->add_option("--lidar-frame", o->frames.lidar_frame, "Lidar frame name")
      ->capture_default_str();
  cmd->add_flag("--inverse", o->frames.inverse,
                "ROS/URDF: publish the camera as child of the lidar (T_lidar_camera)");
  cmd->callback([o, exit_code] { *exit_code = RunExport(*o); });
}

}  // namespace ringcal::cli
