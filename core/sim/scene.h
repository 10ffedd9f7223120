// The simulated world (paper section V.A): target boards with a printed black ring and a hole, or
// a printed chessboard, a background wall behind them and an optional ground plane, all placed in
// the lidar frame.
//
// Board frame (T_lidar_board maps it into the lidar frame): origin at the ring centre (the
// chessboard's centre), x to the board's right and y to its top as seen from the sensors, z the
// board normal pointing toward the sensors. The board is the rectangle |x| <= width/2,
// |y| <= height/2 of the plane z = 0.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "domain/target.h"
#include "geometry/rigid3.h"

namespace ringcal::sim {

// What a ray hits.
// kRing is the black ring, kSquare a chessboard's black square: both dark to camera and lidar.
enum class Surface { kNone, kBoard, kRing, kSquare, kWall, kGround };

// A ray whose direction's dot product with a plane's unit normal is smaller than this in size runs
// parallel to the plane and never meets it (unitless; the ray casts of the scene and of the lidar's
// beam counts).
inline constexpr double kParallelRayEpsilon = 1e-12;

struct BoardShape {
  double outer_radius = kDefaultRingOuterRadius;  // m, outer edge of the printed ring
  double inner_radius = kDefaultRingInnerRadius;  // m, inner edge of the ring = border of the hole
  double width = 1.0, height = 1.0;
  bool has_hole = true;  // false: a plain board (a distractor for the lidar)
  bool has_ring = true;
  // A chessboard printed on the board instead of the ring (has_hole and has_ring false): its
  // squares centred on the board, inner_corners[0] along the width. The square at the pattern's
  // lower left corner is black.
  std::optional<ChessboardSpec> chessboard;
  bool IsChessboard() const { return chessboard.has_value(); }
  // Whether the printed pattern is dark at (x, y) of the board frame.
  bool DarkSquareAt(double x, double y) const;
};

struct Board {
  Rigid3 T_lidar_board;
  BoardShape shape;
};

struct Scene {
  std::vector<Board> boards;    // boards[0] is the calibration target
  double wall_distance = 15.0;  // m, plane x = wall_distance in the lidar frame
  bool room = false;  // also walls at x = -wall_distance and y = +-wall_distance (a 360 deg view)
  std::optional<double> ground_height;  // m below the lidar origin: plane z = -ground_height
};

struct RayHit {
  Surface surface = Surface::kNone;
  double distance = 0;  // along the unit ray
  int board = -1;       // index into Scene::boards when a board was hit
};

// The nearest surface hit by the ray origin + s * direction (direction of unit length), s > 0,
// everything expressed in the lidar frame.
RayHit CastRay(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

// The same scene seen from another frame: T_frame_lidar maps lidar points into that frame.
class SceneInFrame {
 public:
  SceneInFrame(const Scene& scene, const Rigid3& T_frame_lidar);
  RayHit Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

 private:
  struct Plane {
    Eigen::Vector3d normal;
    double offset;  // points p with normal . p = offset
    Surface surface;
  };
  struct FramedBoard {
    Eigen::Matrix3d R_board_frame;
    Eigen::Vector3d t_board_frame;
    BoardShape shape;
  };
  std::vector<FramedBoard> boards_;
  std::vector<Plane> planes_;
};

}  // namespace ringcal::sim
