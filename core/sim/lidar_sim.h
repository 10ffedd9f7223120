// A multi-layer lidar (paper section II.B): N scan layers at fixed elevations, a constant
// azimuth step, Gaussian noise along the beam, dropout and a maximum range. Every beam is
// ray-cast against the scene.
#pragma once

#include <random>
#include <vector>

#include "io/scan_io.h"
#include "sim/scene.h"

namespace ringcal::sim {

struct LidarModel {
  int layers = 4;
  double layer_spacing_deg = 0.8;     // elevation step between adjacent layers
  double elevation_offset_deg = 0.0;  // elevation of the middle of the layer fan
  double azimuth_step_deg = 0.25;
  double azimuth_min_deg = -50.0;  // field of view around the lidar's x axis (left = +)
  double azimuth_max_deg = 50.0;
  double range_noise = 0.02;  // m, 1-sigma along the beam
  double dropout = 0.0;       // probability that a return is lost
  double max_range = 80.0;    // m
  bool Check(std::string* why) const;

  // Elevation of layer i in radians; layer 0 is the lowest.
  double Elevation(int layer) const;
};

// One scan. The azimuths start at a random offset in [0, step) (rotating scanners do not repeat
// their azimuths). Layer indices go into ScanPoint::layer; intensity is the surface's
// reflectivity in [0, 100].
Scan SimulateScan(const Scene& scene, const LidarModel& lidar, std::mt19937_64& rng);

// Noise-free, offset-free scan, for checks (how many layers cross the hole).
Scan SimulateIdealScan(const Scene& scene, const LidarModel& lidar, double azimuth_offset_deg = 0);

// For each layer, the number of beams that pass through the hole of scene.boards[board], that is
// beams whose ray crosses the board plane inside the hole radius.
std::vector<int> BeamsThroughHole(const Scene& scene, const LidarModel& lidar, int board = 0);

}  // namespace ringcal::sim
