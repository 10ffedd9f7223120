// `ringcal calibrate DATASET`: detections, the extrinsic solve and the result file, with a
// progress line on a terminal and a readable summary at the end.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/cli_app.h"
#include "cli/dataset_argument.h"
#include "cli/progress.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "io/exports.h"
#include "io/result.h"
#include "pipeline/parameters.h"
#include "pipeline/report_html.h"
#include "pipeline/session.h"
#include "pipeline/summary_text.h"

namespace ringcal::cli {

namespace {

struct CalibrateCommandOptions {
  std::string dataset;  // or a workbench session file (.ringcal)
  std::string output = "result.json";
  std::string camera_model;
  std::string intrinsics;
  std::string principal_point;
  std::string reject;
  std::vector<std::string> exports;
  std::string report;
  std::string method = extrinsic::ToString(extrinsic::CalibrateOptions{}.method);
  bool no_leave_one_out = false;
  double max_sigma_mm = 1000 * extrinsic::CalibrateOptions{}.max_translation_sigma;
  std::vector<std::string> sets;  // KEY=VALUE, over the session file's and the options above
  // Which of the options with a default were typed: only those change a session file's values.
  bool method_given = false, max_sigma_given = false;
};

// The named options over the session file's (or the defaults): only those typed change it, each
// through its parameter's check.
Status NamedOptions(const CalibrateCommandOptions& c, pipeline::SessionOptions* options) {
  auto set = [&](const char* flag, const char* key, const ParameterValue& v) {
    const Status s = pipeline::FindParameter(key)->Set(v, options);
    return s.Prefixed(std::string(flag) + ": ");
  };
  if (!c.camera_model.empty())
    if (Status s = set("--camera-model", "camera_model", c.camera_model); !s.ok()) return s;
  if (!c.principal_point.empty()) {
    const std::string& p = c.principal_point;
    double x = 0, y = 0;
    char comma = 0, extra = 0;
    if (p == "free") {
      options->principal_point = pipeline::PrincipalPoint::kFree;
    } else if (p == "centre" || p == "center") {
      options->principal_point = pipeline::PrincipalPoint::kCentre;
    } else if (p == "given") {
      options->principal_point = pipeline::PrincipalPoint::kGiven;
    } else if (std::sscanf(p.c_str(), "%lf %c %lf %c", &x, &comma, &y, &extra) == 3 &&
               comma == ',' && std::isfinite(x) && std::isfinite(y)) {
      options->principal_point = pipeline::PrincipalPoint::kValue;
      for (auto [key, v] : {std::pair{"principal_point_x", x}, {"principal_point_y", y}})
        if (Status s = set("--principal-point", key, v); !s.ok()) return s;
    } else {
      return Status::Error(
          StatusCode::kBadValue,
          "--principal-point must be free, centre, given or X,Y in pixels, not '" + p + "'");
    }
  }
  if (c.method_given)
    if (Status s = set("--method", "method", c.method); !s.ok()) return s;
  if (c.no_leave_one_out) options->solver.leave_one_out = false;
  if (c.max_sigma_given)  // typed in mm
    if (Status s = set("--max-sigma", "max_translation_sigma", c.max_sigma_mm / 1000); !s.ok())
      return s;
  return Status::Ok();
}

int RunCalibrate(const CalibrateCommandOptions& c) {
  std::vector<ExportRequest> exports;
  for (const std::string& spec : c.exports) {
    auto request = ParseExportRequest(spec);
    if (!request) return BadInput(request);
    exports.push_back(*request);
  }
  const std::string ext = std::filesystem::path(c.output).extension().string();
  if (ext != ".json" && ext != ".yaml" && ext != ".yml")
    return BadInput(StatusCode::kBadValue,
                    "-o '" + c.output + "': the result file must end in .json, .yaml or .yml");

  if (!c.report.empty()) {
    const std::filesystem::path report(c.report), folder = report.parent_path();
    const std::string rext = report.extension().string();
    if (rext != ".html" && rext != ".htm")
      return BadInput(StatusCode::kBadValue,
                      "--report '" + c.report + "': the report file must end in .html");
    if (!folder.empty() && !std::filesystem::is_directory(folder))
      return BadInput(StatusCode::kNotFound, "--report '" + c.report + "': the folder '" +
                                                 folder.string() + "' does not exist");
  }

  auto session =
      OpenDatasetArgument(c.dataset, c.intrinsics, c.sets,
                          [&](pipeline::SessionOptions* o) { return NamedOptions(c, o); });
  if (!session) return BadInput(session);
  std::vector<std::filesystem::path> outputs{c.output};
  for (const ExportRequest& e : exports) outputs.push_back(e.path);
  if (!c.report.empty()) outputs.push_back(c.report);
  if (const Status clash = CheckOutputs(outputs, session->InputFiles()); !clash.ok())
    return BadInput(clash);
  for (const std::filesystem::path& out : outputs)  // before minutes of solving, not after
    if (const Status s = CheckWritable(out); !s.ok()) return BadInput(s);
  std::stringstream ids(c.reject);
  std::string id;
  while (std::getline(ids, id, ','))
    if (!id.empty() && !session->Reject(id))
      return BadInput(StatusCode::kNotFound, "--reject: no pose '" + id + "' in the dataset");

  ProgressLine progress;
  auto outcome = session->Solve(
      nullptr, [&](const std::string& stage, double f) { progress.Update(stage, f); });
  progress.Done();
  for (const pipeline::PoseState& p : session->poses()) {
    WarnUnreadScans(p.id, p.unread_scans);
    if (!p.Usable())
      std::cerr << "ringcal: pose '" << p.id << "' not usable: " << p.Verdict() << "\n";
  }
  if (session->IntrinsicsEstimated() && session->intrinsics_estimate())
    std::fputs(
        pipeline::FormatIntrinsicsEstimate(session->camera_model(), *session->intrinsics_estimate())
            .c_str(),
        stdout);
  if (!outcome.result) {
    const bool refused = outcome.summary.Refused();
    // The reason's code in brackets, for scripts: nothing is written, so stderr is all they get.
    std::cerr << "ringcal: calibration " << (refused ? "refused" : "not possible") << " ["
              << ReasonName(outcome.summary.code) << "]: " << outcome.summary.message << "\n";
    return kExitCannotCalibrate;
  }
  // Every output is written whole first, then all are renamed into place together: a run that
  // fails here leaves none of them, and no earlier file half-replaced.
  StagedFiles files;
  auto result_text = ResultFileText(*outcome.result, c.output);
  if (!result_text) return BadInput(result_text);
  if (const Status s = files.Add(c.output, *result_text); !s.ok()) return BadInput(s);
  for (const ExportRequest& e : exports) {
    auto text = ExportToText(e.format, *outcome.result);
    if (!text) return BadInput(text.code(), FileError(e.path, "not written: " + text.message()));
    if (const Status s = files.Add(e.path, *text); !s.ok()) return BadInput(s);
  }
  const std::string summary = pipeline::FormatSummary(outcome.summary, *outcome.result);
  if (!c.report.empty()) {
    ProgressLine drawing;
    const Status s = files.Add(
        c.report, pipeline::CalibrationReportHtml(
                      *session, *outcome.result, summary,
                      [&](const std::string& stage, double f) { drawing.Update(stage, f); }));
    drawing.Done();
    if (!s.ok()) return BadInput(s);
  }
  if (const Status s = files.Commit(); !s.ok()) return BadInput(s);
  std::fputs(summary.c_str(), stdout);
  std::printf("\nresult written to %s\n", c.output.c_str());
  if (!c.report.empty()) std::printf("report written to %s\n", c.report.c_str());
  for (const ExportRequest& e : exports)
    std::printf("%s export written to %s\n", ToString(e.format).c_str(), e.path.string().c_str());
  return kExitOk;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<CalibrateCommandOptions>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Solve T_camera_lidar from a dataset");
  cmd->add_flag_callback(
      "--help-parameters",
      [] {
        std::fputs(pipeline::ParametersHelp().c_str(), stdout);
        throw CLI::Success();
      },
      "List the parameters --set takes, with their units, ranges and defaults, and exit");
  cmd->add_option("DATASET", o->dataset,
                  "Dataset folder, its dataset.yaml, or a workbench session (.ringcal): its "
                  "parameters, rejected poses and regions")
      ->required();
  cmd->add_option("-o,--output", o->output, "Result file (.json or .yaml)")->capture_default_str();
  cmd->add_option("--camera-model", o->camera_model,
                  "given (default with intrinsics; a chessboard's default tests the file on its "
                  "corners and refits it when they refute it), joint (default without: two-focal "
                  "refined with the lidar's circles), two-focal or one-focal");
  cmd->add_option("--intrinsics", o->intrinsics, "Camera intrinsics file (OpenCV or ROS YAML)");
  cmd->add_option(
      "--principal-point", o->principal_point,
      "With joint/two-focal/one-focal: free, centre, given (the intrinsics file's) or X,Y; "
      "default given with a file, else free");
  cmd->add_option("--reject", o->reject, "Pose ids to leave out, comma-separated");
  cmd->add_option("--export", o->exports, "FORMAT:FILE (opencv, kitti, ros, urdf, autoware)");
  cmd->add_option("--report", o->report,
                  "Also write a self-contained HTML report: the transform, the poses and their "
                  "overlays");
  CLI::Option* method =
      cmd->add_option("--method", o->method, "refine, arun (initial guess only) or icp")
          ->capture_default_str();
  CLI::Option* max_sigma =
      cmd->add_option("--max-sigma", o->max_sigma_mm,
                      "Refuse (exit " + std::to_string(kExitCannotCalibrate) +
                          ") a result whose translation 1-sigma is above this, mm (0: no limit)")
          ->capture_default_str();
  AddSetOption(cmd, &o->sets);
  cmd->add_flag("--no-leave-one-out", o->no_leave_one_out, "Skip the per-pose influence check");
  cmd->callback([o, exit_code, method, max_sigma] {
    o->method_given = method->count() > 0;
    o->max_sigma_given = max_sigma->count() > 0;
    *exit_code = RunCalibrate(*o);
  });
}

}  // namespace ringcal::cli
