// The simulated lidars: spinning multi-layer lidars (paper section II.B and the 16- to 128-layer
// sensors of today: N scan layers at the elevations of the real sensor's table, a constant
// azimuth step over a sector or a whole 360 deg sweep) and non-repetitive solid-state lidars
// (a Risley-prism rosette, where a "scan" is an integration time). Gaussian noise along the beam,
// dropout (more of it on the black ring, which returns little light) and a maximum range. Every
// beam is ray-cast against the scene. The presets are in sim/lidar_presets.h.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "domain/scan.h"
#include "sim/scene.h"

namespace ringcal::sim {

enum class ScanPattern { kSpinning, kRosette };

// deg: an azimuth field at least this wide is a whole turn (SeesAllAround: the room's walls, the
// sweep's seam). It is 1e-3 deg short of 360, far looser than LidarModel::Check's 1e-9 deg
// tolerance over 360 (lidar_sim.cpp's kFieldOverTurnToleranceDeg): a field 359.9995 deg wide is
// taken as all around though it is not a whole turn.
inline constexpr double kAllAroundSweepDeg = 359.999;

// A non-repetitive scanner: two prisms turning at rates whose ratio is not rational deflect one
// beam by up to `fov/2` along a rose curve that never closes, so the covered part of the field of
// view grows with the integration time.
struct RosetteModel {
  double fov_x_deg = 38.4;  // full field of view across (azimuth), deg
  double fov_y_deg = 38.4;  // full field of view up-down (elevation), deg
  double points_per_second = 100000;
  double scan_time_s = 0.1;                          // integration time of one scan
  double prism_hz[2] = {7294 / 60.0, -4664 / 60.0};  // the two prisms' turning rates
};

struct LidarModel {
  std::string name = "paper";
  ScanPattern pattern = ScanPattern::kSpinning;
  int layers = 4;
  double layer_spacing_deg = 0.8;     // elevation step between adjacent layers (no table)
  double elevation_offset_deg = 0.0;  // added to every elevation: the fan's tilt
  // The real sensor's layer elevations, lowest first, deg; empty: `layers` uniform layers
  // `layer_spacing_deg` apart, centred on the horizon.
  std::vector<double> elevation_table_deg;
  double azimuth_step_deg = 0.25;
  double azimuth_min_deg = -50.0;  // field of view around the lidar's x axis (left = +)
  double azimuth_max_deg = 50.0;
  double range_noise = 0.02;  // m, 1-sigma along the beam
  double dropout = 0.0;       // probability that a return is lost
  double dark_dropout = 0.0;  // further probability on the black print (low reflectivity)
  double min_range = 0.0;     // m, nearer returns are lost (the sensor's blind zone)
  // A weak return reads long: the black print (ring, squares) this much farther, m. The real
  // recording's VLP-16 read its board's black squares 8 to 19 mm behind the white, 12 mm median
  // (docs/real-data).
  double dark_range_bias = 0.0;
  // A beam is a spot: full angle of its cone, mrad (0: a ray), its energy spread evenly over it.
  // The return is the strongest of what the spot covers (its share of the spot times reflectivity
  // over range squared): a spot that covers enough of a near bright board returns from it and the
  // board looks larger, by less than the spot's radius and more the farther the background; a
  // dark print before a bright background looks smaller.
  double beam_divergence_mrad = 0.0;
  double max_range = 80.0;     // m
  bool ring_field = true;      // the scans carry the layer index (PCD field "ring")
  bool ring_from_top = false;  // ring 0 is the highest layer (Ouster), else the lowest (Velodyne)
  RosetteModel rosette;        // pattern == kRosette
  bool Check(std::string* why) const;

  // Elevation of layer i in radians; layer 0 is the lowest.
  double Elevation(int layer) const;
  double LowestElevation() const;   // rad, of the lowest beam (either pattern)
  double HighestElevation() const;  // rad
  int RingIndex(int layer) const { return ring_from_top ? layers - 1 - layer : layer; }
  bool SeesAllAround() const { return azimuth_max_deg - azimuth_min_deg >= kAllAroundSweepDeg; }
};

// One scan. Spinning: the azimuths start at a random offset in [0, step) (rotating scanners do not
// repeat their azimuths). Rosette: the prisms start at a random time. Layer indices go into
// ScanPoint::layer when the model has a ring field; intensity is the surface's reflectivity in
// [0, 100].
Scan SimulateScan(const Scene& scene, const LidarModel& lidar, std::mt19937_64& rng);

// Noise-free, offset-free scan, for checks (how many layers cross the hole).
Scan SimulateIdealScan(const Scene& scene, const LidarModel& lidar, double azimuth_offset_deg = 0);

// For each layer, the number of beams that pass through the hole of scene.boards[board], that is
// beams whose ray crosses the board plane inside the hole radius. Empty for a rosette.
std::vector<int> BeamsThroughHole(const Scene& scene, const LidarModel& lidar, int board = 0);

// For each layer, the number of beams that land on the board of scene.boards[board] (its plane
// inside its rectangle), whatever stands in front of it. Empty for a rosette.
std::vector<int> BeamsOnBoard(const Scene& scene, const LidarModel& lidar, int board = 0);

// Whether the whole hole of scene.boards[board] lies inside the lidar's field of view, `margin`
// inside its edges (rad).
bool HoleInFieldOfView(const Scene& scene, const LidarModel& lidar, double margin, int board = 0);

}  // namespace ringcal::sim
