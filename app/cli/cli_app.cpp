#include "cli/cli_app.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "common/quiet_libraries.h"
#include "common/version.h"

namespace ringcal::cli {

void WarnUnreadScans(const std::string& pose_id, const std::vector<std::string>& reasons) {
  for (const std::string& why : reasons)
    std::cerr << "ringcal: warning: pose '" << pose_id << "': a scan is left out: " << why << "\n";
}

int BadInput(const Status& status) {
  std::cerr << "ringcal: error [" << StatusCodeName(status.code()) << "]: " << status.message()
            << "\n";
  // ringcal's own fault is not the input's: the exit status says so too.
  return status.code() == StatusCode::kInternal ? kExitInternalError : kExitBadInput;
}

int BadInput(StatusCode code, const std::string& message) {
  return BadInput(Status::Error(code, message));
}

int Run(int argc, char** argv) {
  try {
    QuietThirdPartyLogging();
    spdlog::set_default_logger(spdlog::stderr_color_mt("ringcal"));
    spdlog::set_pattern("ringcal: %^%l%$: %v");

    CLI::App app{
        "ringcal: extrinsic calibration between a multi-layer lidar and a camera, from a few poses "
        "of a target board: a printed black ring around a circular hole, or a chessboard.",
        "ringcal"};
    app.set_version_flag("--version", std::string(kSoftware));
    app.require_subcommand(1);
    app.footer(
        "Exit status: " + std::to_string(kExitOk) + " success, " + std::to_string(kExitBadInput) +
        " bad input (the file, the reason and its kind on stderr), " +
        std::to_string(kExitCannotCalibrate) + " calibration not possible, " +
        std::to_string(kExitInternalError) + " internal error.\nFile formats: docs/formats.md.");
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "Log debug messages");

    int exit_code = kExitOk;
    AddCalibrateCommand(app, &exit_code);
    AddCheckCommand(app, &exit_code);
    AddDetectCommand(app, &exit_code);
    AddEvaluateCommand(app, &exit_code);
    AddExportCommand(app, &exit_code);
    AddIntrinsicsCommand(app, &exit_code);
    AddOverlayCommand(app, &exit_code);
    AddSimulateCommand(app, &exit_code);
    AddStudyCommand(app, &exit_code);
    app.parse_complete_callback(
        [&] { spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info); });

    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::Success& e) {  // a listing such as calibrate --help-parameters, printed
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      app.exit(e);  // prints the reason and the usage
      return kExitBadInput;
    }
    return exit_code;
  } catch (const std::exception& e) {
    std::cerr << "ringcal: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
}

}  // namespace ringcal::cli
