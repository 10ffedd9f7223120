// Random target poses in the common field of view of the lidar and the camera, constrained as
// the paper says: every lidar layer crosses the hole, and the whole ring is inside the image. A
// chessboard board: every layer of a few-layer fan crosses the board, or a lidar with an elevation
// table sees the whole board; the whole board is inside the image.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "common/status.h"
#include "sim/simulation_options.h"

namespace ringcal::sim {

struct PoseFaults {
  int swapped_with = -1;  // index of the pose whose image this pose got; -1 = none
  bool occluded = false;
  bool second_board = false;
  bool second_target = false;
  bool few_layers = false;
  std::string Describe() const;  // "" when the pose is clean
};

struct SampledPose {
  std::string id;
  Scene scene;                          // scene.boards[0] is the target
  std::vector<int> beams_through_hole;  // per layer; a chessboard's: the beams on its board
  PoseFaults faults;
};

// The ring's centre and normal of a target board in some frame.
Eigen::Vector3d BoardCentre(const Rigid3& T_frame_board);
Eigen::Vector3d BoardNormal(const Rigid3& T_frame_board);

// Draws options.poses poses (and their faults) by rejection sampling. Fails with a message when
// the constraints cannot be met (the rig's fields of view do not overlap enough).
StatusOr<std::vector<SampledPose>> SamplePoses(const SimulationOptions& options,
                                               std::mt19937_64& rng);

// Whether every point of the ring's outer circle (a chessboard's: of the board's outline)
// projects inside the image with the margin, and the camera sees the board's front at less than
// 75 deg from its normal.
bool TargetInImage(const Board& target, const SimulationOptions& options);

// A board centred at `centre` (lidar frame) facing the lidar's vertical axis, then turned by yaw
// (about the vertical), pitch and roll (about its own axes), rad.
Rigid3 PlaceBoard(const Eigen::Vector3d& centre, double yaw, double pitch, double roll);

}  // namespace ringcal::sim
