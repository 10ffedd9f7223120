#include "sim/simulation_options.h"

#include <cmath>

#include "common/input_limits.h"
#include "geometry/rotation.h"
#include "sim/number_text.h"

namespace ringcal::sim {

namespace {

// Poses a simulated dataset may hold, the placed boards with them: any dataset's bound, which
// also bounds the rejection sampling (up to pose_sampler.cpp's kMaxTries draws a pose) and the
// files written. The ids run p01 to p1000 ("p%02d"), so from p100 on they no longer sort by name.
constexpr int kMaxSimPoses = kMaxPoses;
// Scans a pose may hold: its files are scan_000.pcd to scan_999.pcd (simulator.cpp's "%03d"), so
// this limit and that format change together.
constexpr int kMaxSimScansPerPose = 1000;
// m: a placed board stands within 1 km of the lidar; a farther one is a typo, not a pose.
constexpr double kMaxPlacedBoardDistanceM = 1e3;
// m: targets stand farther than this from the lidar; a nearer board would fill the camera's
// image.
constexpr double kMinTargetDistanceM = 0.5;
// deg: yaw and pitch limits stay below this; a board turned further is seen edge-on by both
// sensors.
constexpr double kMaxBoardTurnDeg = 80;
// px: the smallest image side; below it no ring fits inside the image with its margin.
constexpr int kMinSimImageSidePx = 16;
// m: the wall stands at least this far behind the farthest target, so that the lidar sees the
// hole's depth jump.
constexpr double kMinWallGapM = 1.0;
// The chessboard scenario, as the real recording holds its board: nearest and farthest distance
// (m) and the largest roll in the board's plane (deg, a diamond). ringcal simulate's help states
// them from UseChessboard's result.
constexpr double kChessboardDistanceMinM = 1.5, kChessboardDistanceMaxM = 4.0;
constexpr double kChessboardRollMaxDeg = 45.0;

}  // namespace

Rigid3 ExtrinsicFromAngles(double alpha_deg, double beta_deg, double rho_deg,
                           const Eigen::Vector3d& delta) {
  constexpr double kDeg = M_PI / 180.0;
  Eigen::Matrix3d r0;
  r0 << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return Rigid3(
      RotationX(alpha_deg * kDeg) * RotationY(beta_deg * kDeg) * RotationZ(rho_deg * kDeg) * r0,
      delta);
}

SimulationOptions SimulationOptions::Default() {
  SimulationOptions o;
  o.camera.fx = 820.0;
  o.camera.fy = 805.0;
  o.camera.cx = 323.4;
  o.camera.cy = 238.7;
  o.camera.image_width = 640;
  o.camera.image_height = 480;
  o.T_camera_lidar = ExtrinsicFromAngles(6.0, 0.4, -0.3, Eigen::Vector3d(0.05, 1.0, 1.6));
  return o;
}

Intrinsics SimulationOptions::FisheyeCamera() {
  Intrinsics k;
  k.lens = LensModel::kFisheye;
  k.fx = 820.0;
  k.fy = 819.3;
  k.cx = 643.1;
  k.cy = 397.6;
  // k1..k4 of the real fisheye in ../shared/realdata/acfr-vlp16 (camera_info.yaml): its
  // polynomial grows to 69 deg off the axis; this image's corners are 60 deg off it.
  k.distortion = {-0.0540096, -0.0784275, 0.0959641, -0.0515253};
  k.image_width = 1280;
  k.image_height = 800;
  return k;
}

BoardShape SimulationOptions::RecordedChessboard() {
  BoardShape b;
  b.has_hole = b.has_ring = false;
  b.width = 0.61;
  b.height = 0.85;
  ChessboardSpec c;
  c.inner_corners = {5, 7};
  c.square = 0.095;
  b.chessboard = c;
  return b;
}

void SimulationOptions::UseChessboard(const BoardShape& board) {
  target = board;
  // As the recording holds it: nearer than a ring target, and turned up to a diamond in its plane.
  distance_min = kChessboardDistanceMinM;
  distance_max = kChessboardDistanceMaxM;
  roll_max_deg = kChessboardRollMaxDeg;
}

SimulationOptions SimulationOptions::Paper() {
  SimulationOptions o = Default();
  o.poses = 7;
  o.scans_per_pose = 20;
  o.T_camera_lidar = ExtrinsicFromAngles(11.0, -1.0, 0.5, Eigen::Vector3d(-0.2, 0.8, 1.8));
  return o;
}

bool SimulationOptions::Check(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (poses < 1 || poses > kMaxSimPoses)
    return fail("--poses must be 1 to " + std::to_string(kMaxSimPoses));
  if (placed_boards.size() > static_cast<size_t>(kMaxSimPoses - poses))
    return fail("the poses and the placed boards are more than " + std::to_string(kMaxSimPoses));
  if (scans_per_pose < 1 || scans_per_pose > kMaxSimScansPerPose)
    return fail("--scans must be 1 to " + std::to_string(kMaxSimScansPerPose));
  for (const Rigid3& b : placed_boards)
    if (!b.IsFinite() || b.translation().norm() > kMaxPlacedBoardDistanceM)
      return fail("a placed board must be a finite pose within " +
                  NumberText(kMaxPlacedBoardDistanceM / 1000) + " km of the lidar");
  if (!(distance_min > kMinTargetDistanceM) || !(distance_max >= distance_min))
    return fail("the target distances must satisfy " + NumberText(kMinTargetDistanceM) +
                " m < min <= max");
  if (!(yaw_max_deg >= 0 && yaw_max_deg < kMaxBoardTurnDeg && pitch_max_deg >= 0 &&
        pitch_max_deg < kMaxBoardTurnDeg))
    return fail("yaw and pitch limits must be in [0, " + NumberText(kMaxBoardTurnDeg) + ") deg");
  if (!(target_azimuth_max_deg > 0 && target_azimuth_max_deg <= 180))
    return fail("the targets' azimuth limit must be in (0, 180] deg");
  std::string reason;
  if (target.IsChessboard()) {
    if (!DatasetTarget(target).Check(&reason)) return fail(reason);
    if (target.has_hole || target.has_ring)
      return fail("a chessboard board has neither the ring nor its hole");
    if (faults.occluded || faults.few_layers || faults.second_target)
      return fail("a chessboard takes the faults mismatched and second-board only");
    if (contour_noise_px > 0) return fail("--pixel-noise writes ring contours: not a chessboard's");
    if (!write_intrinsics)
      return fail("a chessboard needs its intrinsics (ringcal estimates them from the ring)");
  } else {
    if (!(target.inner_radius > 0 && target.outer_radius > target.inner_radius))
      return fail("the target radii must satisfy 0 < inner < outer");
    if (2 * target.outer_radius > std::min(target.width, target.height))
      return fail("the ring does not fit on the board");
  }
  if (!lidar.Check(&reason)) return fail(reason);
  if (min_layers_crossing < 0 ||
      (lidar.pattern == ScanPattern::kSpinning && min_layers_crossing > lidar.layers))
    return fail("--min-layers must be 0 to the lidar's " + std::to_string(lidar.layers) +
                " layers");
  if (!camera.Check(&reason)) return fail("camera: " + reason);
  if (camera.image_width < kMinSimImageSidePx || camera.image_height < kMinSimImageSidePx)
    return fail("the camera image must be at least " + std::to_string(kMinSimImageSidePx) + "x" +
                std::to_string(kMinSimImageSidePx) + " pixels");
  if (!render.Check(&reason)) return fail(reason);
  if (!(wall_distance > distance_max + kMinWallGapM))
    return fail("the wall must stand at least " + NumberText(kMinWallGapM) +
                " m behind the farthest target");
  if (faults.mismatched_pairs < 0 || faults.occluded < 0 || faults.second_board < 0 ||
      faults.few_layers < 0 || faults.second_target < 0)
    return fail("fault counts must not be negative");
  if (faults.Total() > poses)
    return fail("more faulty poses (" + std::to_string(faults.Total()) + ") than poses");
  if (image_format != "png" && image_format != "jpg")
    return fail("the image format must be png or jpg");
  if (!(contour_noise_px >= 0 && contour_noise_px <= kMaxContourNoisePx))
    return fail("--pixel-noise must be 0 to " + NumberText(kMaxContourNoisePx) + " px");
  return true;
}

std::mt19937_64 SeededRng(uint64_t seed, int item, int purpose) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                    static_cast<uint32_t>(item), static_cast<uint32_t>(purpose)};
  return std::mt19937_64(seq);
}

TargetSpec DatasetTarget(const BoardShape& shape) {
  TargetSpec t;
  if (shape.chessboard) {
    t.type = TargetType::kChessboard;
    t.chessboard = *shape.chessboard;
    t.board_width = shape.width;
    t.board_height = shape.height;
    return t;
  }
  t.outer_radius = shape.outer_radius;
  t.inner_radius = shape.inner_radius;
  t.board_width = shape.width;
  t.board_height = shape.height;
  return t;
}

}  // namespace ringcal::sim
