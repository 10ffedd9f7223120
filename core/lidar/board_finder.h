// Finding the target board in a pose's merged scans: the hole's gaps say where to look, a RANSAC
// plane (PCL) and the connected parts of its inliers (lidar/point_grid.h) around them give the
// board, and the checks reject the background wall, the ground and boards without a hole.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "domain/dataset.h"
#include "lidar/beams.h"
#include "lidar/hole_border.h"

namespace ringcal::lidar {

struct BoardFinderOptions {
  double plane_threshold = 0.06;    // m, RANSAC inlier distance (3 sigma of the range noise)
  double cluster_tolerance = 0.5;   // m, parts of the plane's inliers closer than this are one
  double max_ground_tilt_deg = 30;  // a plane whose normal is this close to vertical is ground
  int max_candidates = 6;           // hole candidates examined, best first
};

struct BoardCandidate {
  PlaneFit plane;
  std::vector<const Beam*> board;  // the board's points (plane inliers of its cluster)
  std::vector<Gap> gaps;           // gaps whose both sides lie on the board
  int layers_with_gaps = 0;
  Eigen::Vector3d centre_guess;  // mean of the gaps' middles
};

struct BoardSearch {
  // Boards with a hole, the most layers with gaps first. A gap between two boards side by side
  // can pass for a hole here; the circle fit tells them apart (lidar_detector.cpp).
  std::vector<BoardCandidate> candidates;
  std::vector<std::string> rejected;  // why the other places were not a board with a hole
};

// target_size: the ring's outer radius and the board's half diagonal, for the search region.
BoardSearch FindBoard(const std::vector<Beam>& beams, const std::vector<Gap>& gaps,
                      double outer_radius, double board_half_diagonal,
                      const BoardFinderOptions& options);

// "(x, y, z) m" with centimetre precision, for messages.
std::string FormatPoint(const Eigen::Vector3d& p);

// Least-squares plane through points, normal oriented toward the lidar origin.
PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points);

}  // namespace ringcal::lidar
