// The DATASET argument of `calibrate` and `detect`: a dataset folder or its manifest, or a
// workbench session file (.ringcal), opened with its parameters, rejections and regions; and the
// --set KEY=VALUE option both take.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/status.h"
#include "pipeline/session.h"

namespace CLI {
class App;
}

namespace ringcal::cli {

// Opens DATASET. `edit` changes the options (the session file's, else the defaults) as the
// command's own flags say, then `sets` (KEY=VALUE each) are applied; a Status either returns is
// bad input. Opening's warnings are printed.
StatusOr<pipeline::Session> OpenDatasetArgument(
    const std::string& dataset, const std::string& intrinsics, const std::vector<std::string>& sets,
    const std::function<Status(pipeline::SessionOptions*)>& edit = {});

// --set KEY=VALUE, repeatable, into *sets.
void AddSetOption(CLI::App* cmd, std::vector<std::string>* sets);

}  // namespace ringcal::cli
