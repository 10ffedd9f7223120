#include "sim/lidar_sim.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/input_limits.h"
#include "sim/number_text.h"

namespace ringcal::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

// The lidar reflectivity of each surface, on the scans' intensity scale [0, 100]: white board,
// black print (ring, squares), wall, ground. It scores a spot's returns (StrongestReturn), so it
// decides which surface a divergent spot returns from, and it is the points' intensity.
constexpr float kBoardReflectivity = 80.0f, kPrintReflectivity = 10.0f;
constexpr float kWallReflectivity = 40.0f, kGroundReflectivity = 20.0f;

// LidarModel::Check's limits. m: a weak return reads long by millimetres, never by a metre.
constexpr double kMaxDarkRangeBiasM = 1.0;
// mrad: beyond some 6 deg of full angle a spot of kSpotRays rays is no model of a beam.
constexpr double kMaxBeamDivergenceMrad = 100;
// deg: a Risley-prism scanner sees forward, a half space at most, across and up-down.
constexpr double kMaxRosetteFovDeg = 180;
// points/s: real solid-state lidars draw 100,000 to 240,000; the top bounds a scan's beams
// (with kMaxScanTimeS, 2e7 of them, each cast kSpotRays times).
constexpr double kMinRosettePointRate = 1000, kMaxRosettePointRate = 2e6;
// s: a rosette scan's integration time; with the point rate it bounds the work per scan.
constexpr double kMinScanTimeS = 0.01, kMaxScanTimeS = 10;
// deg: the azimuth step stays above this; it bounds a sweep's columns (360,000 a layer).
constexpr double kMinAzimuthStepDeg = 0.001;
// deg: an azimuth field may be a whole turn wide, and wider by kFieldOverTurnToleranceDeg of
// rounding only. SeesAllAround (lidar_sim.h's kAllAroundSweepDeg) takes 1e-3 deg short of a turn
// as all around, a far looser tolerance than this one.
constexpr double kFullTurnDeg = 360.0, kFieldOverTurnToleranceDeg = 1e-9;

// Margins of the azimuth window in which a board's beams are counted (AzimuthWindow): m added to
// the reach, deg added each side, room for a yawed board. Too small a window counts too few beams
// and rejects good poses without a word.
constexpr double kBeamWindowReachMarginM = 0.05, kBeamWindowMarginDeg = 1.0;
// m: the window's half width is taken at least this far out horizontally, so that a board
// straight above the lidar does not divide by zero.
constexpr double kMinHorizontalRangeM = 1e-3;
// deg: a window wider than any field of view, -kWholeFieldDeg to kWholeFieldDeg: every beam.
constexpr double kWholeFieldDeg = 1e9;
// s: a rosette scan starts at a random time within this window, so that no two scans share their
// beams.
constexpr double kRosetteStartWindowS = 1000.0;
// Points of a hole's rim that must lie inside the field of view (HoleInFieldOfView): one every
// 10 deg of the rim.
constexpr int kHoleRimSamples = 36;

// A whole number with its thousands grouped, as the point rate's message writes its top:
// "2,000,000".
std::string GroupedThousands(double whole) {
  std::string digits = NumberText(whole);
  for (size_t end = digits.size(); end > 3; end -= 3) digits.insert(end - 3, ",");
  return digits;
}

float Reflectivity(Surface s) {
  switch (s) {
    case Surface::kBoard:
      return kBoardReflectivity;
    case Surface::kRing:
    case Surface::kSquare:
      return kPrintReflectivity;
    case Surface::kWall:
      return kWallReflectivity;
    case Surface::kGround:
      return kGroundReflectivity;
    case Surface::kNone:
      break;
  }
  return 0.0f;
}

Eigen::Vector3d BeamDirection(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

// Every beam of one spinning scan whose azimuth lies in [from_deg, to_deg] (the whole field when
// the window is wider): visit(layer, direction).
template <typename Visit>
void ForEachSpinningBeam(const LidarModel& lidar, double offset_deg, double from_deg, double to_deg,
                         Visit visit) {
  // A whole sweep has 360 / step columns; a sector its two ends.
  const int steps = lidar.SeesAllAround()
                        ? static_cast<int>(std::lround(360.0 / lidar.azimuth_step_deg))
                        : static_cast<int>(std::floor(
                              (lidar.azimuth_max_deg - lidar.azimuth_min_deg - offset_deg) /
                              lidar.azimuth_step_deg)) +
                              1;
  const double start = lidar.azimuth_min_deg + offset_deg;
  int first = 0, last = steps - 1;
  if (to_deg - from_deg < lidar.azimuth_max_deg - lidar.azimuth_min_deg) {
    first = std::max(0, static_cast<int>(std::floor((from_deg - start) / lidar.azimuth_step_deg)));
    last =
        std::min(steps - 1, static_cast<int>(std::ceil((to_deg - start) / lidar.azimuth_step_deg)));
  }
  for (int layer = 0; layer < lidar.layers; ++layer) {
    const double elevation = lidar.Elevation(layer);
    for (int k = first; k <= last; ++k) {
      const double azimuth = (start + k * lidar.azimuth_step_deg) * kDeg;
      visit(layer, BeamDirection(azimuth, elevation));
    }
  }
}

// The rosette's beam at time t (s): the sum of the two prisms' unit deflections, halved, lies in
// the unit disc; scaled to the field of view.
Eigen::Vector3d RosetteDirection(const LidarModel& lidar, double t) {
  const RosetteModel& r = lidar.rosette;
  const double a = 2 * M_PI * r.prism_hz[0] * t, b = 2 * M_PI * r.prism_hz[1] * t;
  const double x = 0.5 * (std::cos(a) + std::cos(b)), y = 0.5 * (std::sin(a) + std::sin(b));
  return BeamDirection(x * 0.5 * r.fov_x_deg * kDeg,
                       y * 0.5 * r.fov_y_deg * kDeg + lidar.elevation_offset_deg * kDeg);
}

template <typename Visit>
void ForEachRosetteBeam(const LidarModel& lidar, double start_time, Visit visit) {
  const auto n = static_cast<long>(lidar.rosette.points_per_second * lidar.rosette.scan_time_s);
  for (long k = 0; k < n; ++k)
    visit(-1, RosetteDirection(lidar, start_time + k / lidar.rosette.points_per_second));
}

// The azimuth window (deg) seen from the lidar in which a board's beams within `reach` (m) of its
// centre lie, with room for a yawed board.
void AzimuthWindow(const Board& b, double reach, double* from_deg, double* to_deg) {
  const Eigen::Vector3d c = b.T_lidar_board.translation();
  const double az = std::atan2(c.y(), c.x()) / kDeg;
  const double d = std::max(c.head<2>().norm(), kMinHorizontalRangeM);
  const double half =
      std::atan((reach + kBeamWindowReachMarginM) / d) / kDeg + kBeamWindowMarginDeg;
  *from_deg = az - half;
  *to_deg = az + half;
}

// Per layer, the beams whose ray crosses the plane of scene.boards[board] within `reach` of its
// centre at a point (x, y) of the board frame where inside(x, y).
template <typename Inside>
std::vector<int> CountBeams(const Scene& scene, const LidarModel& lidar, int board, double reach,
                            const Inside& inside) {
  if (lidar.pattern == ScanPattern::kRosette) return {};
  std::vector<int> count(static_cast<size_t>(lidar.layers), 0);
  const Board& b = scene.boards.at(static_cast<size_t>(board));
  const Rigid3 T_board_lidar = b.T_lidar_board.Inverse();
  double from = -kWholeFieldDeg, to = kWholeFieldDeg;
  AzimuthWindow(b, reach, &from, &to);
  auto visit = [&](int layer, const Eigen::Vector3d& dir) {
    const Eigen::Vector3d o = T_board_lidar.translation();
    const Eigen::Vector3d d = T_board_lidar.rotation() * dir;
    if (std::abs(d.z()) < kParallelRayEpsilon) return;
    const double s = -o.z() / d.z();
    if (s <= 0) return;
    if (inside(o.x() + s * d.x(), o.y() + s * d.y())) ++count[static_cast<size_t>(layer)];
  };
  // A window across the +-180 deg seam of a 360 deg sweep is visited as two windows.
  ForEachSpinningBeam(lidar, 0.0, from, to, visit);
  if (lidar.SeesAllAround() && from < lidar.azimuth_min_deg)
    ForEachSpinningBeam(lidar, 0.0, from + 360, to + 360, visit);
  if (lidar.SeesAllAround() && to > lidar.azimuth_max_deg)
    ForEachSpinningBeam(lidar, 0.0, from - 360, to - 360, visit);
  return count;
}

// Rays across a beam's spot, its energy spread evenly over the footprint: kSpotRays on a sunflower
// (Vogel) spiral over the footprint's disc, the outermost within 2 % of its rim. The footprint was
// once its axis and six rays on the rim: its hexagon made the hole's apparent edge depend on
// where along the edge a layer crossed (the return switched as whole rays crossed the edge), which
// no real spot does, and it pulled the centres of the holes only two layers cross 10-14 mm up or
// down (bench/lidar_models.cpp).
constexpr int kSpotRays = 19;
constexpr double kGoldenAngle = 2.39996322972865332;  // rad, pi (3 - sqrt 5)

// What a beam of the given divergence returns: the strongest of the surfaces its spot covers,
// each scored by its share of the spot's rays times its reflectivity over its range squared, at
// the mean range of its rays. A ray beam (0 divergence) returns what its axis hits.
RayHit StrongestReturn(const SceneInFrame& world, const Eigen::Vector3d& dir,
                       double divergence_rad) {
  if (divergence_rad <= 0) return world.Cast(Eigen::Vector3d::Zero(), dir);
  const Eigen::Vector3d u = dir.unitOrthogonal(), v = dir.cross(u);
  const double t = std::tan(divergence_rad / 2);
  std::array<RayHit, kSpotRays> hits;  // a beam's rays, cast for every beam of every scan
  for (int k = 0; k < kSpotRays; ++k) {
    const double rho = std::sqrt((k + 0.5) / kSpotRays), a = k * kGoldenAngle;
    hits[static_cast<size_t>(k)] =
        world.Cast(Eigen::Vector3d::Zero(),
                   (dir + rho * t * (std::cos(a) * u + std::sin(a) * v)).normalized());
  }
  RayHit best;
  double best_score = 0;
  for (const RayHit& h : hits) {
    if (h.surface == Surface::kNone) continue;
    int count = 0;
    double range = 0;
    for (const RayHit& o : hits)
      if (o.surface == h.surface && o.board == h.board) ++count, range += o.distance;
    range /= count;
    const double score = count * Reflectivity(h.surface) / (range * range);
    if (score > best_score) best_score = score, best = {h.surface, range, h.board};
  }
  return best;
}

}  // namespace

bool LidarModel::Check(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (!(range_noise >= 0)) return fail("the range noise must not be negative");
  if (!(dropout >= 0 && dropout < 1) || !(dark_dropout >= 0 && dark_dropout < 1))
    return fail("the dropout must be in [0, 1)");
  if (!(max_range > 0) || !(min_range >= 0 && min_range < max_range))
    return fail("the range limits must satisfy 0 <= minimum < maximum");
  if (!(std::abs(dark_range_bias) <= kMaxDarkRangeBiasM))
    return fail("the dark range bias must be within " + NumberText(kMaxDarkRangeBiasM) + " m");
  if (!(beam_divergence_mrad >= 0 && beam_divergence_mrad <= kMaxBeamDivergenceMrad))
    return fail("the beam divergence must be 0 to " + NumberText(kMaxBeamDivergenceMrad) + " mrad");
  if (pattern == ScanPattern::kRosette) {
    const RosetteModel& r = rosette;
    if (!(r.fov_x_deg > 0 && r.fov_x_deg <= kMaxRosetteFovDeg && r.fov_y_deg > 0 &&
          r.fov_y_deg <= kMaxRosetteFovDeg))
      return fail("the rosette's field of view must be in (0, " + NumberText(kMaxRosetteFovDeg) +
                  "] deg");
    if (!(r.points_per_second >= kMinRosettePointRate &&
          r.points_per_second <= kMaxRosettePointRate))
      return fail("the rosette's point rate must be " + NumberText(kMinRosettePointRate) + " to " +
                  GroupedThousands(kMaxRosettePointRate) + " per second");
    if (!(r.scan_time_s >= kMinScanTimeS && r.scan_time_s <= kMaxScanTimeS))
      return fail("the integration time of a scan must be " + NumberText(kMinScanTimeS) + " to " +
                  NumberText(kMaxScanTimeS) + " s");
    return true;
  }
  if (layers < 1 || layers > kMaxLidarLayers)
    return fail("the lidar needs 1 to " + std::to_string(kMaxLidarLayers) + " layers");
  if (!elevation_table_deg.empty()) {
    if (static_cast<int>(elevation_table_deg.size()) != layers)
      return fail("the elevation table must hold one elevation a layer");
    if (!std::is_sorted(elevation_table_deg.begin(), elevation_table_deg.end()))
      return fail("the elevation table must go from the lowest layer up");
  } else if (!(layer_spacing_deg > 0)) {
    return fail("the layer spacing must be positive");
  }
  if (!(azimuth_step_deg > kMinAzimuthStepDeg))
    return fail("the azimuth step must be above " + NumberText(kMinAzimuthStepDeg) + " deg");
  if (!(azimuth_max_deg > azimuth_min_deg)) return fail("the azimuth field of view is empty");
  if (azimuth_max_deg - azimuth_min_deg > kFullTurnDeg + kFieldOverTurnToleranceDeg)
    return fail("the azimuth field of view is more than " + NumberText(kFullTurnDeg) + " deg");
  return true;
}

double LidarModel::Elevation(int layer) const {
  if (!elevation_table_deg.empty())
    return (elevation_offset_deg + elevation_table_deg[static_cast<size_t>(layer)]) * kDeg;
  return (elevation_offset_deg + (layer - 0.5 * (layers - 1)) * layer_spacing_deg) * kDeg;
}

double LidarModel::LowestElevation() const {
  if (pattern == ScanPattern::kRosette)
    return (elevation_offset_deg - 0.5 * rosette.fov_y_deg) * kDeg;
  return Elevation(0);
}

double LidarModel::HighestElevation() const {
  if (pattern == ScanPattern::kRosette)
    return (elevation_offset_deg + 0.5 * rosette.fov_y_deg) * kDeg;
  return Elevation(layers - 1);
}

Scan SimulateScan(const Scene& scene, const LidarModel& lidar, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  const SceneInFrame world(scene, Rigid3::Identity());
  Scan scan;
  scan.has_intensity = true;
  scan.has_layer = lidar.ring_field && lidar.pattern == ScanPattern::kSpinning;
  const double divergence = lidar.beam_divergence_mrad * 1e-3;
  auto beam = [&](int layer, const Eigen::Vector3d& dir) {
    const RayHit hit = StrongestReturn(world, dir, divergence);
    const double n = noise(rng);  // drawn for every beam, so one change does not shift the rest
    const double u = unit(rng);
    if (hit.surface == Surface::kNone || hit.distance > lidar.max_range) return;
    if (hit.distance < lidar.min_range) return;
    const bool dark = hit.surface == Surface::kRing || hit.surface == Surface::kSquare;
    const double lost = lidar.dropout + (dark ? lidar.dark_dropout : 0.0);
    if (u < lost) return;
    const double range = hit.distance + lidar.range_noise * n + (dark ? lidar.dark_range_bias : 0);
    if (range <= 0) return;
    const Eigen::Vector3d p = range * dir;
    scan.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                           static_cast<float>(p.z()), Reflectivity(hit.surface),
                           scan.has_layer ? lidar.RingIndex(layer) : -1});
  };
  if (lidar.pattern == ScanPattern::kRosette) {
    ForEachRosetteBeam(lidar, kRosetteStartWindowS * unit(rng), beam);
  } else {
    const double offset = lidar.azimuth_step_deg * unit(rng);
    ForEachSpinningBeam(lidar, offset, -kWholeFieldDeg, kWholeFieldDeg, beam);
  }
  return scan;
}

Scan SimulateIdealScan(const Scene& scene, const LidarModel& lidar, double azimuth_offset_deg) {
  const SceneInFrame world(scene, Rigid3::Identity());
  Scan scan;
  scan.has_intensity = true;
  scan.has_layer = lidar.ring_field && lidar.pattern == ScanPattern::kSpinning;
  auto beam = [&](int layer, const Eigen::Vector3d& dir) {
    const RayHit hit = world.Cast(Eigen::Vector3d::Zero(), dir);
    if (hit.surface == Surface::kNone || hit.distance > lidar.max_range) return;
    const Eigen::Vector3d p = hit.distance * dir;
    scan.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                           static_cast<float>(p.z()), Reflectivity(hit.surface),
                           scan.has_layer ? lidar.RingIndex(layer) : -1});
  };
  if (lidar.pattern == ScanPattern::kRosette)
    ForEachRosetteBeam(lidar, 0.0, beam);
  else
    ForEachSpinningBeam(lidar, azimuth_offset_deg, -kWholeFieldDeg, kWholeFieldDeg, beam);
  return scan;
}

std::vector<int> BeamsThroughHole(const Scene& scene, const LidarModel& lidar, int board) {
  const BoardShape& shape = scene.boards.at(static_cast<size_t>(board)).shape;
  const double r2 = shape.inner_radius * shape.inner_radius;
  return CountBeams(scene, lidar, board, shape.inner_radius,
                    [&](double x, double y) { return x * x + y * y < r2; });
}

std::vector<int> BeamsOnBoard(const Scene& scene, const LidarModel& lidar, int board) {
  const BoardShape& shape = scene.boards.at(static_cast<size_t>(board)).shape;
  return CountBeams(scene, lidar, board, 0.5 * std::hypot(shape.width, shape.height),
                    [&](double x, double y) {
                      return std::abs(x) <= 0.5 * shape.width && std::abs(y) <= 0.5 * shape.height;
                    });
}

bool HoleInFieldOfView(const Scene& scene, const LidarModel& lidar, double margin, int board) {
  const Board& b = scene.boards.at(static_cast<size_t>(board));
  for (int k = 0; k < kHoleRimSamples; ++k) {
    const double a = 2 * M_PI * k / kHoleRimSamples;
    const Eigen::Vector3d p =
        b.T_lidar_board *
        Eigen::Vector3d(b.shape.inner_radius * std::cos(a), b.shape.inner_radius * std::sin(a), 0);
    const double az = std::atan2(p.y(), p.x());
    const double el = std::atan2(p.z(), p.head<2>().norm());
    if (lidar.pattern == ScanPattern::kRosette) {
      // Inside the ellipse of the field of view.
      const double ex = az / (0.5 * lidar.rosette.fov_x_deg * kDeg - margin);
      const double ey = (el - lidar.elevation_offset_deg * kDeg) /
                        (0.5 * lidar.rosette.fov_y_deg * kDeg - margin);
      if (ex * ex + ey * ey > 1.0) return false;
    } else {
      if (el < lidar.LowestElevation() + margin || el > lidar.HighestElevation() - margin)
        return false;
      if (!lidar.SeesAllAround() && (az < lidar.azimuth_min_deg * kDeg + margin ||
                                     az > lidar.azimuth_max_deg * kDeg - margin))
        return false;
    }
  }
  return true;
}

}  // namespace ringcal::sim
