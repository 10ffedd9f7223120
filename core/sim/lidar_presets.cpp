#include "sim/lidar_presets.h"

namespace ringcal::sim {

namespace {

// Real sensors lose a return now and then, and more of them on a matte black print: the
// probability of a lost return anywhere, and the further one on the print, of every preset but
// the paper's (which loses none).
constexpr double kTypicalDropout = 0.005, kTypicalDarkDropout = 0.03;
// m: the blind zone nearer than which a spinning preset, and a rosette preset, return nothing.
constexpr double kSpinningMinRangeM = 0.5, kRosetteMinRangeM = 1.0;

// Layer elevations from `lowest` in `count` equal steps up to `highest`, deg.
std::vector<double> Uniform(int count, double lowest, double highest) {
  std::vector<double> e;
  for (int i = 0; i < count; ++i) e.push_back(lowest + (highest - lowest) * i / (count - 1));
  return e;
}

// A whole 360 deg sweep of `columns` azimuths.
void AllAround(LidarModel* m, int columns) {
  m->azimuth_min_deg = -180.0;
  m->azimuth_max_deg = 180.0;
  m->azimuth_step_deg = 360.0 / columns;
}

LidarModel Spinning(const std::string& name, std::vector<double> elevations, int columns,
                    double range_noise, double max_range) {
  LidarModel m;
  m.name = name;
  m.layers = static_cast<int>(elevations.size());
  m.elevation_table_deg = std::move(elevations);
  AllAround(&m, columns);
  m.range_noise = range_noise;
  m.max_range = max_range;
  m.dropout = kTypicalDropout;
  m.dark_dropout = kTypicalDarkDropout;
  m.min_range = kSpinningMinRangeM;
  return m;
}

LidarModel Rosette(const std::string& name, double fov_x_deg, double fov_y_deg,
                   double points_per_second) {
  LidarModel m;
  m.name = name;
  m.pattern = ScanPattern::kRosette;
  m.ring_field = false;
  m.rosette.fov_x_deg = fov_x_deg;
  m.rosette.fov_y_deg = fov_y_deg;
  m.rosette.points_per_second = points_per_second;
  m.rosette.scan_time_s = 0.1;
  m.range_noise = 0.02;
  m.max_range = 200.0;
  m.dropout = kTypicalDropout;
  m.dark_dropout = kTypicalDarkDropout;
  m.min_range = kRosetteMinRangeM;
  m.azimuth_min_deg = -0.5 * fov_x_deg;
  m.azimuth_max_deg = 0.5 * fov_x_deg;
  return m;
}

}  // namespace

const std::vector<std::string>& LidarPresetNames() {
  static const std::vector<std::string> names = {"paper",  "vlp16",   "hdl32e",      "vlp32c",
                                                 "os1-64", "os1-128", "livox-mid40", "livox-avia"};
  return names;
}

StatusOr<LidarModel> LidarPreset(const std::string& name) {
  if (name == "paper") return LidarModel();  // 4 layers 0.8 deg apart, +-50 deg, 0.25 deg step
  // Velodyne VLP-16: 16 layers 2 deg apart over -15..+15 deg, 0.2 deg at 10 Hz (1800 columns),
  // +-3 cm accuracy. Its spot and its weak returns' long reading as the real recording shows
  // them (docs/real-data): 12 mm long on the black print, and a 5.5 mrad spot, whose board edges
  // lie 2.53 mrad of their range out on the simulated chessboard rig (the recording's: 2.59,
  // `ringcal_bench_sim_chessboard` and `ringcal_bench_real_chessboard`).
  if (name == "vlp16") {
    LidarModel m = Spinning(name, Uniform(16, -15.0, 15.0), 1800, 0.015, 100.0);
    m.beam_divergence_mrad = 5.5;
    m.dark_range_bias = 0.012;
    return m;
  }
  // Velodyne HDL-32E: the elevations of its calibration table (-30.67 to +10.67 deg in steps of
  // 1.33 deg), 0.16 deg at 10 Hz.
  if (name == "hdl32e") return Spinning(name, Uniform(32, -30.67, 10.67), 2250, 0.02, 100.0);
  // Velodyne VLP-32C: 32 layers packed around the horizon (0.33 deg apart between -4 and +2 deg),
  // spread to -25 and +15 deg.
  if (name == "vlp32c")
    return Spinning(name, {-25.0,  -15.639, -11.31, -8.843, -7.254, -6.148, -5.333, -4.667,
                           -4.0,   -3.667,  -3.333, -3.0,   -2.667, -2.333, -2.0,   -1.667,
                           -1.333, -1.0,    -0.667, -0.333, 0.0,    0.333,  0.667,  1.0,
                           1.333,  1.667,   2.333,  3.333,  4.667,  7.0,    10.333, 15.0},
                    1800, 0.015, 200.0);
  // Ouster OS1-64 and OS1-128: a uniform 45 deg fan (-22.5..+22.5), 1024 and 2048 columns, ring 0
  // at the top.
  if (name == "os1-64" || name == "os1-128") {
    const bool big = name == "os1-128";
    LidarModel m =
        Spinning(name, Uniform(big ? 128 : 64, -22.5, 22.5), big ? 2048 : 1024, 0.015, 120.0);
    m.ring_from_top = true;
    return m;
  }
  // Livox Mid-40: a 38.4 deg round field, 100,000 points a second along a rosette that never
  // repeats; no layers, no ring field.
  if (name == "livox-mid40") return Rosette(name, 38.4, 38.4, 100000);
  // Livox Avia: a 70.4 x 77.2 deg field at 240,000 points a second. Its six-laser pattern is
  // drawn as one rosette of the same rate and field.
  if (name == "livox-avia") return Rosette(name, 70.4, 77.2, 240000);
  std::string known;
  for (const std::string& n : LidarPresetNames()) known += (known.empty() ? "" : ", ") + n;
  return Status::Error(StatusCode::kBadValue,
                       "unknown lidar '" + name + "' (known: " + known + ")");
}

}  // namespace ringcal::sim
