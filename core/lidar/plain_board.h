// The lidar side of a board without a hole (a chessboard's): the board among the clutter of a
// real scene (floor, walls, stands, people) from its size and flatness, its plane, its edge
// points per scan line with the edge-bias correction, and the known rectangle fitted in the
// plane. For layered scans (spinning lidars): each layer is cut into runs where the range jumps,
// runs that overlap on neighbouring layers are one object, and an object whose flat part has the
// board's size is a candidate.
#pragma once

#include <string>
#include <vector>

#include "common/verdict.h"
#include "domain/target.h"
#include "lidar/beams.h"
#include "lidar/board_rectangle.h"
#include "lidar/hole_border.h"

namespace ringcal::lidar {

struct PlainBoardOptions {
  // Neighbouring beams of a layer whose ranges differ by more than range_jump plus
  // range_jump_fraction of the range lie on different objects. A board turned 60 deg away, 0.2 deg
  // beams at 5 m, steps 3 cm in range; a VLP-16's noise adds a few more.
  double range_jump = 0.08;           // m
  double range_jump_fraction = 0.02;  // of the range
  double plane_threshold = 0.06;      // m, RANSAC inlier distance (3 sigma of the range noise)
  double size_tolerance = 0.2;        // fraction of the board's sides, for its extents
  int min_points = 30;                // on the board
  int min_layers = 3;                 // layers crossing it: two fix no rectangle's turn
  double max_ground_tilt_deg = 30;    // a flat part whose normal is this close to vertical: floor
  double max_edge_rms = 0.03;         // m, edge points about the fitted rectangle
  bool correct_edge_bias = true;
  bool Check(std::string* why) const;
};

struct PlainBoardDetection : Verdict {  // verdict: "ok", or why this candidate is not the board
  PlaneFit plane;
  // rad: 1-sigma of the plane's normal about its worst-determined axis, from the points' scatter
  // about the plane and their spread in it. A few layers see a thin band, whose tilt is loose.
  double normal_sigma = 0;
  std::vector<Eigen::Vector3d> board_points;  // its bright returns (lidar/dark_returns.h)
  int dark_returns = 0;  // returns on its dark print, left out of board_points and the plane
  // Where each layer of each scan leaves the board (two at most; an end hidden behind something
  // nearer is not an edge), moved onto the plane, corrected for the edge bias.
  std::vector<Eigen::Vector3d> edge_points;
  std::vector<int> edge_layers;  // the layer of each edge point
  RectangleFit rectangle;
  int layers_on_board = 0;
  double score = 0;  // lower is better: the rectangle's edge fit and extent misfit, m
};

// The candidates of the layered beams (merged scans of one pose), the likeliest board first. Each
// has its verdict; none usable when nothing in the scene is a flat board-sized object.
std::vector<PlainBoardDetection> FindPlainBoards(const std::vector<Beam>& beams, int scans,
                                                 const TargetSpec& target,
                                                 const PlainBoardOptions& options = {});

}  // namespace ringcal::lidar
