// The `ringcal` command line: subcommands built on CLI11, each in a cmd_*.cpp of its own.
#pragma once

#include <string>
#include <vector>

#include "common/status.h"

namespace CLI {
class App;
}

namespace ringcal::cli {

// Exit status of every subcommand (docs/formats.md section 4).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;         // unreadable or invalid file or option
inline constexpr int kExitCannotCalibrate = 3;  // too few usable poses, degenerate, not converged
inline constexpr int kExitInternalError = 1;    // ringcal's own fault (an exception escaped)

// Parses argv, runs the subcommand, returns the exit status. Never throws.
int Run(int argc, char** argv);

// "ringcal: error [<kind>]: <message>" on stderr, the kind being the status code's name (what a
// script compares; docs/formats.md lists them); returns kExitBadInput (kExitInternalError for
// kInternal).
int BadInput(const Status& status);
int BadInput(StatusCode code, const std::string& message);
template <typename T>
int BadInput(const StatusOr<T>& failed) {
  return BadInput(failed.status());
}

// "ringcal: warning: pose 'ID': a scan is left out: <why>" for each scan of the pose that could
// not be read: the pose goes on with the others, but the user hears which file and why.
void WarnUnreadScans(const std::string& pose_id, const std::vector<std::string>& reasons);

// Each subcommand registers its options on `app` and returns the callback's exit code through
// *exit_code when it runs.
void AddCalibrateCommand(CLI::App& app, int* exit_code);
void AddCheckCommand(CLI::App& app, int* exit_code);
void AddDetectCommand(CLI::App& app, int* exit_code);
void AddEvaluateCommand(CLI::App& app, int* exit_code);
void AddExportCommand(CLI::App& app, int* exit_code);
void AddIntrinsicsCommand(CLI::App& app, int* exit_code);
void AddOverlayCommand(CLI::App& app, int* exit_code);
void AddSimulateCommand(CLI::App& app, int* exit_code);
void AddStudyCommand(CLI::App& app, int* exit_code);

}  // namespace ringcal::cli
