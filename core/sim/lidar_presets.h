// Named lidars for `ringcal simulate --lidar NAME` and the benchmarks: the paper's 4-layer lidar,
// today's spinning lidars with their real elevation tables and column counts, and non-repetitive
// solid-state lidars. docs/simulator.md lists them.
#pragma once

#include <string>
#include <vector>

#include "common/status.h"
#include "sim/lidar_sim.h"

namespace ringcal::sim {

// The preset names, in the order the help lists them.
const std::vector<std::string>& LidarPresetNames();

// The model of a preset; an unknown name is an error that lists the known ones.
StatusOr<LidarModel> LidarPreset(const std::string& name);

}  // namespace ringcal::sim
