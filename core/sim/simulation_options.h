// Everything `ringcal simulate` can be told: the rig (lidar, camera, extrinsic), the target, the
// poses, the noise and the faults to inject.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "camera/intrinsics.h"
#include "domain/dataset.h"
#include "geometry/rigid3.h"
#include "sim/camera_sim.h"
#include "sim/lidar_sim.h"
#include "sim/scene.h"

namespace ringcal::sim {

// The simulator's extrinsic parameterisation (the paper's alpha, beta, rho and Delta):
//
//     T_camera_lidar = [ Rx(alpha) * Ry(beta) * Rz(rho) * R0 | delta ]
//
// R0 turns the lidar's axes (x forward, y left, z up) into the camera's optical axes (x right,
// y down, z forward): p_camera = R0 p_lidar, R0 = [0 -1 0; 0 0 -1; 1 0 0]. The elementary
// rotations are then about the camera's own x, y and z axes: alpha > 0 pitches the camera down
// (the lidar's forward axis appears above the image centre), beta turns it right, rho rolls it
// clockwise. delta is the lidar origin in the camera frame (metres): the paper's Delta of eq. 3.
Rigid3 ExtrinsicFromAngles(double alpha_deg, double beta_deg, double rho_deg,
                           const Eigen::Vector3d& delta);

// px: the largest contour noise `ringcal simulate --pixel-noise` and the study take; beyond it a
// ring's contour is no ellipse.
inline constexpr double kMaxContourNoisePx = 50;

struct Faults {
  int mismatched_pairs = 0;  // pairs of poses whose images are exchanged
  int occluded = 0;          // poses whose ring is partly hidden (in the image)
  int second_board = 0;      // poses with a second, hole-less board in view
  int few_layers = 0;        // poses where one layer only crosses the hole
  int second_target = 0;     // poses with a second target (ring and hole) beside the first
  // Summed in 64 bits: counts read from a command line may each be near INT_MAX.
  int64_t Total() const {
    return 2 * int64_t{mismatched_pairs} + occluded + second_board + few_layers + second_target;
  }
};

struct SimulationOptions {
  uint64_t seed = 1;
  int poses = 8;
  int scans_per_pose = 10;
  // Target placement, in the lidar frame: distance to the ring centre, and the board's turn away
  // from facing the lidar.
  double distance_min = 3.0, distance_max = 8.0;  // m
  double yaw_max_deg = 35.0, pitch_max_deg = 20.0, roll_max_deg = 10.0;
  // How far from the lidar's x axis a target may stand, deg: the camera looks forward (a wide
  // fisheye sees farther to the sides).
  double target_azimuth_max_deg = 60.0;
  int min_beams_through_hole = 3;  // per layer, for the layer to count as crossing the hole
  // Layers that must cross the hole. 0: every layer of a uniform fan (the paper's rule, for
  // lidars of few layers), and lidar::kFewestLayersOnHole (2) for a lidar with an elevation table.
  int min_layers_crossing = 0;
  double image_margin_px = 8.0;  // the whole ring stays this far inside the image

  BoardShape target;
  LidarModel lidar;
  Intrinsics camera;  // true intrinsics (image size included)
  CameraRenderOptions render;
  Rigid3 T_camera_lidar;
  double wall_distance = 15.0;  // m, background wall behind the targets (lidar x)
  double ground_height = 0.5;   // m, the lidar's height over the ground; <= 0 = no ground
  Faults faults;
  // Boards placed as told (T_lidar_board, as PlaceBoard gives), after the random poses: the pose a
  // calibration's next-pose hint asks for, say. They carry no fault; one the camera cannot see
  // whole fails the run. The random poses are the same with or without them.
  std::vector<Rigid3> placed_boards;

  std::string image_format = "png";  // png or jpg
  bool write_intrinsics = true;      // camera.yaml in the dataset (the true intrinsics)
  double contour_noise_px = 0.0;     // > 0: also write noisy ring contours (the paper's sigma_b)

  // A realistic rig: lidar in the bumper, camera behind the windshield 1 m higher and 1.6 m
  // further back, pitched 6 deg down; 640x480 camera with fx != fy.
  static SimulationOptions Default();
  // A 1280x800 fisheye (fx 820) with the distortion of the real recording's lens.
  static Intrinsics FisheyeCamera();
  // The board of the real recording ../shared/realdata/acfr-vlp16: 5 x 7 inner corners of
  // 95 mm squares on a 0.61 x 0.85 m board.
  static BoardShape RecordedChessboard();
  // A chessboard board for the target, held as the recording holds it: nearer (1.5 to 4 m) and
  // turned up to 45 deg in its plane, a diamond.
  void UseChessboard(const BoardShape& board);
  // The paper's section V.A: delta = [-0.2, 0.8, 1.8] m, angles 11, -1, 0.5 deg, 7 poses,
  // 20 scans per pose, 640x480.
  static SimulationOptions Paper();

  bool Check(std::string* why) const;
};

// A generator of its own for each item (a pose of `simulate`, a trial of `study`) and purpose,
// so that the items do not depend on each other's random draws.
std::mt19937_64 SeededRng(uint64_t seed, int item, int purpose);

// The dataset's description of a simulated target.
TargetSpec DatasetTarget(const BoardShape& shape);

}  // namespace ringcal::sim
