#include "sim/pose_sampler.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "camera/projection.h"
#include "geometry/rotation.h"
#include "lidar/lidar_detector.h"

namespace ringcal::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kMaxTries = 20000;
// How far inside the lidar's field of view the sampled boards stay. deg: a target's centre in
// azimuth (the sampled azimuths); deg: a rosette's hole all round (the field's edge is sampled
// thinly); rad, unlike the two before it (about 2.9 deg): a distractor's centre in azimuth. That
// one is compared with azimuths in rad, no round number of degrees converts to exactly 0.05 rad,
// and the sampled poses depend on every bit of it.
constexpr double kTargetAzimuthMarginDeg = 4.0;
constexpr double kRosetteMarginDeg = 1.0;
constexpr double kDistractorAzimuthMarginRad = 0.05;
// deg: the clear gap in azimuth between the target's and a distractor's extents is drawn from
// this range: never over the hole, near enough to tempt the detector.
constexpr double kDistractorGapMinDeg = 1.0, kDistractorGapMaxDeg = 4.0;
// m: a distractor stands within this much of the target's distance, so that depth alone does not
// tell them apart.
constexpr double kDistractorDistanceJitterM = 0.5;
// m: the ring centre's height varies by at least this much about the layers' fan, even when the
// fan barely fits in the hole.
constexpr double kMinCentreHeightSpreadM = 0.02;
// A few-layers fault off a uniform fan: the centre stands the hole's radius plus this share of
// the fan's half-height off the fan's middle, where one layer alone may cross the hole (the draws
// where exactly one does are kept).
constexpr double kFewLayersFanShare = 0.3;
// A few-layers fault at the top or bottom edge of the vertical field (a lidar with an elevation
// table, or --min-layers given): the centre's height varies by up to this share of the hole's
// radius either way.
constexpr double kFewLayersJitterShare = 0.5;
// A fan of many layers crosses a chessboard within this share of its shorter side from the
// centre: the board's middle.
constexpr double kChessboardFanReachShare = 0.25;
// Points of the ring's outer circle the in-image test projects: dense enough that no arc leaves
// the image between two of them (a chessboard's outline: kPerSide on each side, 72 in all).
constexpr int kRingOutlinePoints = 72;
// m: a sampled target's centre at least this far ahead of the camera, and every point of its
// outline this far (a pinhole sees points ahead only; a fisheye's board stays in front too);
// its face turned from the camera's ray by at most kMaxFaceAngleDeg (not grazing).
constexpr double kMinCentreDepthM = 0.5, kMinOutlineDepthM = 0.2;
constexpr double kMaxFaceAngleDeg = 75.0;

// A board at `centre` (lidar frame) facing the lidar, then turned by yaw (about the lidar's z),
// pitch (about the board's x) and roll (about its normal).

int LayersCrossing(const std::vector<int>& beams, int min_beams) {
  return static_cast<int>(
      std::count_if(beams.begin(), beams.end(), [&](int n) { return n >= min_beams; }));
}

// The board's four corners in the lidar frame.
std::vector<Eigen::Vector3d> BoardCorners(const Board& b) {
  std::vector<Eigen::Vector3d> corners;
  for (double sx : {-0.5, 0.5})
    for (double sy : {-0.5, 0.5})
      corners.push_back(b.T_lidar_board *
                        Eigen::Vector3d(sx * b.shape.width, sy * b.shape.height, 0));
  return corners;
}

// The height of the board's lowest corner in the lidar frame, m.
double LowestCorner(const Board& b) {
  double low = INFINITY;
  for (const Eigen::Vector3d& c : BoardCorners(b)) low = std::min(low, c.z());
  return low;
}

// Points of what the camera must see whole: the ring's outer circle, a chessboard's board outline.
std::vector<Eigen::Vector3d> TargetOutline(const BoardShape& shape) {
  std::vector<Eigen::Vector3d> out;
  if (shape.IsChessboard()) {
    constexpr int kPerSide = 18;
    const double w = 0.5 * shape.width, h = 0.5 * shape.height;
    for (int k = 0; k < kPerSide; ++k) {
      const double f = -1.0 + 2.0 * k / kPerSide;
      out.emplace_back(f * w, -h, 0);
      out.emplace_back(w, f * h, 0);
      out.emplace_back(-f * w, h, 0);
      out.emplace_back(-w, -f * h, 0);
    }
    return out;
  }
  for (int k = 0; k < kRingOutlinePoints; ++k) {
    const double a = 2 * M_PI * k / kRingOutlinePoints;
    out.emplace_back(shape.outer_radius * std::cos(a), shape.outer_radius * std::sin(a), 0);
  }
  return out;
}

}  // namespace

Rigid3 PlaceBoard(const Eigen::Vector3d& centre, double yaw, double pitch, double roll) {
  Eigen::Vector3d z0(-centre.x(), -centre.y(), 0.0);
  z0.normalize();
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d face;
  face.col(0) = y0.cross(z0);
  face.col(1) = y0;
  face.col(2) = z0;
  return Rigid3(RotationZ(yaw) * face * RotationX(pitch) * RotationZ(roll), centre);
}

std::string PoseFaults::Describe() const {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : "; ") + part; };
  if (swapped_with >= 0) add("mismatched pair: image of another pose");
  if (occluded) add("ring partly occluded in the image");
  if (second_board) add("second board without a hole in view");
  if (second_target) add("second target (ring and hole) in view of both sensors");
  if (few_layers) add("one layer crosses the hole");
  return s;
}

Eigen::Vector3d BoardCentre(const Rigid3& T_frame_board) {
  return T_frame_board.translation();
}
Eigen::Vector3d BoardNormal(const Rigid3& T_frame_board) {
  return T_frame_board.rotation() * Eigen::Vector3d::UnitZ();
}

bool TargetInImage(const Board& target, const SimulationOptions& o) {
  const Rigid3 T_camera_board = o.T_camera_lidar * target.T_lidar_board;
  const Eigen::Vector3d c = BoardCentre(T_camera_board);
  const Eigen::Vector3d n = BoardNormal(T_camera_board);
  if (c.z() < kMinCentreDepthM) return false;
  if (n.dot(-c.normalized()) < std::cos(kMaxFaceAngleDeg * kDeg)) return false;
  std::vector<Eigen::Vector3d> ring;
  for (const Eigen::Vector3d& q : TargetOutline(target.shape)) {
    const Eigen::Vector3d p = T_camera_board * q;
    if (p.z() < kMinOutlineDepthM) return false;
    ring.push_back(p);
  }
  // Inside a fisheye's field of view, by as much as the image margin.
  if (o.render.field_of_view_deg > 0) {
    const double half = 0.5 * o.render.field_of_view_deg * kDeg -
                        o.image_margin_px / std::sqrt(o.camera.fx * o.camera.fy);
    for (const Eigen::Vector3d& p : ring)
      if (p.z() < p.norm() * std::cos(half)) return false;
  }
  const double m = o.image_margin_px;
  for (const Eigen::Vector2d& q : ProjectPoints(o.camera, ring))
    if (q.x() < m || q.y() < m || q.x() > o.camera.image_width - 1 - m ||
        q.y() > o.camera.image_height - 1 - m)
      return false;
  return true;
}

StatusOr<std::vector<SampledPose>> SamplePoses(const SimulationOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };

  // Which poses get which fault: a fixed shuffle of the indices, so faults do not cluster.
  std::vector<int> order(static_cast<size_t>(o.poses));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<PoseFaults> faults(static_cast<size_t>(o.poses));
  size_t next = 0;
  for (int k = 0; k < o.faults.mismatched_pairs; ++k) {
    const int a = order[next++], b = order[next++];
    faults[static_cast<size_t>(a)].swapped_with = b;
    faults[static_cast<size_t>(b)].swapped_with = a;
  }
  for (int k = 0; k < o.faults.occluded; ++k)
    faults[static_cast<size_t>(order[next++])].occluded = true;
  for (int k = 0; k < o.faults.second_board; ++k)
    faults[static_cast<size_t>(order[next++])].second_board = true;
  for (int k = 0; k < o.faults.second_target; ++k)
    faults[static_cast<size_t>(order[next++])].second_target = true;
  for (int k = 0; k < o.faults.few_layers; ++k)
    faults[static_cast<size_t>(order[next++])].few_layers = true;

  // The camera looks forward: targets stay within target_azimuth_max_deg of the lidar's x axis
  // even when the lidar sees all around.
  const double az_min =
      std::max(o.lidar.azimuth_min_deg + kTargetAzimuthMarginDeg, -o.target_azimuth_max_deg);
  const double az_max =
      std::min(o.lidar.azimuth_max_deg - kTargetAzimuthMarginDeg, o.target_azimuth_max_deg);
  const double fan = 0.5 * (o.lidar.layers - 1) * o.lidar.layer_spacing_deg * kDeg;
  const bool rosette = o.lidar.pattern == ScanPattern::kRosette;
  // The paper's rule (every layer crosses the hole) for a uniform fan unless told otherwise;
  // with a real sensor's table, at least min_layers_crossing layers, and when not told the
  // fewest the lidar detector can use (lidar::kFewestLayersOnHole).
  const bool every_layer =
      !rosette && o.min_layers_crossing == 0 && o.lidar.elevation_table_deg.empty();
  const int wanted =
      every_layer ? o.lidar.layers : std::max(lidar::kFewestLayersOnHole, o.min_layers_crossing);
  // How far from the target's centre the layers may cross it, m: the hole's radius. A few
  // layers anywhere across a chessboard's board (half its shorter side; the check on the beams
  // below keeps every layer on it); a fan of many layers holds its middle.
  const bool chessboard = o.target.IsChessboard();
  const double shorter = std::min(o.target.width, o.target.height);
  const double reach = !chessboard   ? o.target.inner_radius
                       : every_layer ? 0.5 * shorter
                                     : kChessboardFanReachShare * shorter;
  std::vector<SampledPose> poses;
  for (int i = 0; i < o.poses; ++i) {
    const PoseFaults& f = faults[static_cast<size_t>(i)];
    bool placed = false;
    for (int attempt = 0; attempt < kMaxTries && !placed; ++attempt) {
      const double d = uniform(o.distance_min, o.distance_max);
      const double az = uniform(az_min, az_max) * kDeg;
      // Height of the ring centre: near the layer fan, or off it for a few-layers fault (where
      // only the outermost layer reaches the hole).
      const double mid = d * std::tan(o.lidar.elevation_offset_deg * kDeg);
      double z = 0;
      if (every_layer) {
        const double spread = reach - d * std::tan(fan);
        z = mid + uniform(-1.0, 1.0) * std::max(kMinCentreHeightSpreadM, spread);
        if (f.few_layers)
          z = mid + (unit(rng) < 0.5 ? -1 : 1) *
                        (o.target.inner_radius + d * std::tan(fan) * kFewLayersFanShare);
      } else {
        // Anywhere in the vertical field of view; a few-layers fault at its top or bottom edge,
        // where only the outermost layers reach the hole.
        double low = o.lidar.LowestElevation(), high = o.lidar.HighestElevation();
        // A chessboard is held with its middle in the layers' fan, as its users do.
        const double middle = chessboard ? std::atan(reach / d) : 0.0;
        if (high - low > 2 * middle) low += middle, high -= middle;
        z = d * std::tan(uniform(low, high));
        if (f.few_layers)
          z = (unit(rng) < 0.5 ? d * std::tan(low) - o.target.inner_radius
                               : d * std::tan(high) + o.target.inner_radius) +
              uniform(-kFewLayersJitterShare, kFewLayersJitterShare) * o.target.inner_radius;
      }
      const Eigen::Vector3d centre(d * std::cos(az), d * std::sin(az), z);
      Board target{PlaceBoard(centre, uniform(-1, 1) * o.yaw_max_deg * kDeg,
                              uniform(-1, 1) * o.pitch_max_deg * kDeg,
                              uniform(-1, 1) * o.roll_max_deg * kDeg),
                   o.target};
      SampledPose pose;
      pose.scene.boards.push_back(target);
      pose.scene.wall_distance = o.wall_distance;
      pose.scene.room = o.lidar.SeesAllAround();
      if (o.ground_height > 0) pose.scene.ground_height = o.ground_height;
      // A board stands on the ground, never in it (checked off the ring's paper path, whose old
      // benchmarks it would change; there the ground is below the layers and out of the image,
      // except for a few-layers fault, which puts the ring at the fan's top or bottom edge, where
      // below it may reach the ground: checked there too, so that the fault stays the lidar's
      // alone and the camera still sees the whole ring).
      if ((!every_layer || chessboard || f.few_layers) && pose.scene.ground_height &&
          LowestCorner(target) < -o.ground_height)
        continue;
      if (rosette) {
        if (f.few_layers)
          return Status::Error(StatusCode::kInconsistent,
                               "a lidar without layers has no few-layers fault");
        if (!HoleInFieldOfView(pose.scene, o.lidar, kRosetteMarginDeg * kDeg)) continue;
      } else {
        pose.beams_through_hole =
            chessboard ? BeamsOnBoard(pose.scene, o.lidar) : BeamsThroughHole(pose.scene, o.lidar);
        const int crossing = LayersCrossing(pose.beams_through_hole, o.min_beams_through_hole);
        // A few-layers fault: one layer through the hole, and no beam of any other (a layer that
        // grazes the hole's edge with a beam or two is one the detector may count).
        if (f.few_layers ? crossing != 1 || LayersCrossing(pose.beams_through_hole, 1) != 1
                         : crossing < wanted)
          continue;
        if (every_layer && !f.few_layers && crossing != o.lidar.layers) continue;
      }
      if (!TargetInImage(target, o)) continue;
      if (f.second_board || f.second_target) {
        // A plain board (or a second target) beside the target, at a similar distance and
        // height, facing the lidar. Placed clear of the target in azimuth, so that it never hides
        // the hole; a second target also in the image, where its ring is a second ring in view.
        const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
        const double d2 = d + uniform(-kDistractorDistanceJitterM, kDistractorDistanceJitterM);
        auto half_width = [](const BoardShape& b, double dist) {
          return std::atan(0.5 * std::hypot(b.width, b.height) / dist);
        };
        BoardShape plain = o.target;
        plain.has_hole = plain.has_ring = f.second_target;
        if (!f.second_target) plain.chessboard.reset();
        const double az2 = az + side * (half_width(o.target, d) + half_width(plain, d2) +
                                        uniform(kDistractorGapMinDeg, kDistractorGapMaxDeg) * kDeg);
        if (az2 < o.lidar.azimuth_min_deg * kDeg + kDistractorAzimuthMarginRad ||
            az2 > o.lidar.azimuth_max_deg * kDeg - kDistractorAzimuthMarginRad)
          continue;
        const Board other{
            PlaceBoard(Eigen::Vector3d(d2 * std::cos(az2), d2 * std::sin(az2), mid), 0, 0, 0),
            plain};
        if (f.second_target && !TargetInImage(other, o)) continue;
        pose.scene.boards.push_back(other);
      }
      pose.faults = f;
      char id[16];
      std::snprintf(id, sizeof(id), "p%02d", i + 1);
      pose.id = id;
      poses.push_back(std::move(pose));
      placed = true;
    }
    if (!placed)
      return Status::Error(
          StatusCode::kInconsistent,
          "cannot place pose " + std::to_string(i + 1) +
              (chessboard
                   ? " so that the lidar's layers cross the board and the board is inside the "
                     "image"
                   : " so that every layer crosses the hole and the ring is inside the image") +
              "; check the extrinsic, the fields of view and the distances");
  }
  for (size_t j = 0; j < o.placed_boards.size(); ++j) {
    SampledPose pose;
    const Board target{o.placed_boards[j], o.target};
    pose.scene.boards.push_back(target);
    pose.scene.wall_distance = o.wall_distance;
    pose.scene.room = o.lidar.SeesAllAround();
    if (o.ground_height > 0) pose.scene.ground_height = o.ground_height;
    if (!rosette)
      pose.beams_through_hole =
          chessboard ? BeamsOnBoard(pose.scene, o.lidar) : BeamsThroughHole(pose.scene, o.lidar);
    char id[16];
    std::snprintf(id, sizeof(id), "p%02d", o.poses + static_cast<int>(j) + 1);
    if (!TargetInImage(target, o))
      return Status::Error(StatusCode::kInconsistent, std::string("placed board ") + id +
                                                          ": the camera does not see it whole");
    pose.id = id;
    poses.push_back(std::move(pose));
  }
  return poses;
}

}  // namespace ringcal::sim
