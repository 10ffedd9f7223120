#include "cli/dataset_argument.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>

#include "pipeline/parameters.h"
#include "pipeline/session_file.h"

namespace ringcal::cli {

StatusOr<pipeline::Session> OpenDatasetArgument(
    const std::string& dataset, const std::string& intrinsics, const std::vector<std::string>& sets,
    const std::function<Status(pipeline::SessionOptions*)>& edit) {
  std::optional<pipeline::SessionFile> file;
  if (std::filesystem::path(dataset).extension() == ".ringcal") {
    auto f = pipeline::ReadSessionFile(dataset);
    if (!f) return f.status();
    file = std::move(*f);
  }
  pipeline::SessionOptions options = file ? file->options : pipeline::SessionOptions{};
  if (edit)
    if (const Status s = edit(&options); !s.ok()) return s;
  for (const std::string& set : sets)
    if (const Status s = pipeline::SetParameterFromText(set, &options); !s.ok()) return s;
  std::vector<std::string> warnings;
  auto session = file ? pipeline::OpenSessionFile(*file, intrinsics, options, &warnings)
                      : pipeline::Session::Open(dataset, intrinsics, options, &warnings);
  for (const std::string& w : warnings) std::cerr << "ringcal: warning: " << w << "\n";
  return session;
}

void AddSetOption(CLI::App* cmd, std::vector<std::string>* sets) {
  cmd->add_option("--set", *sets,
                  "KEY=VALUE: a parameter, as the workbench's Parameters panel has it (ringcal "
                  "calibrate --help-parameters lists them); may be given again for another");
}

}  // namespace ringcal::cli
