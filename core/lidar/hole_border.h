// The hole's border in the scan layers: along every layer the hole is a gap of board points where
// the beams pass through to the background (a depth jump, or no return at all).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lidar/beams.h"

namespace ringcal::lidar {

// A gap in one layer of one scan: the board beams on both sides of it.
struct Gap {
  int scan = 0, layer = 0;
  const Beam* left = nullptr;   // last board beam before the gap (smaller azimuth)
  const Beam* right = nullptr;  // first board beam after it
  int through = 0;              // beams that went through (returns behind the board or none)
  int behind = 0;               // of those, the beams that returned from behind the board
  double step = 0;              // azimuth step of this scan, rad
  // Azimuth from each side's board beam to the nearest beam seen behind the board, rad: one step,
  // or more where returns were lost at the edge; one step each when nothing returned.
  double left_span = 0, right_span = 0;
  Eigen::Vector3d Middle() const { return 0.5 * (left->point + right->point); }
  // A beam lost on a surface looks like a gap too (more often on the black ring, which returns
  // little light); a beam seen behind the board, or kMinLostRun lost in a row, is an opening.
  static constexpr int kMinLostRun = 3;
  bool SeesThrough() const { return behind > 0 || through >= kMinLostRun; }
  double Chord() const { return (left->point - right->point).norm(); }
};

struct GapOptions {
  double depth_jump = 0.5;      // m: a beam this much farther than both sides went through
  double side_agreement = 0.6;  // m: the two sides' ranges differ by at most this much
  // m: the widest gap taken for a hole (hole diameter + margin); the ring's detector takes at most
  // 3 inner radii of its target
  double max_chord = 0.8;
};

// Every gap of every layer of every scan that sees through (Gap::SeesThrough).
std::vector<Gap> FindGaps(const std::vector<Beam>& beams, int scans, const GapOptions& options);

struct PlaneFit {
  Eigen::Vector3d normal;  // unit, toward the lidar (normal . point < 0 on the board)
  double offset = 0;       // plane: normal . p + offset = 0
  double Distance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
};

struct BorderPoint {
  Eigen::Vector3d point;  // lidar frame
  int layer = 0, scan = 0;
  double residual = 0;  // distance to the fitted circle after the fit, m
  double weight = 1;    // robust weight after the fit
};

// Border points of the gaps, two per gap. With edge-bias correction, each is where the ray half
// way from the board beam to the nearest beam seen through the hole (half an azimuth step, unless
// returns were lost at the edge) meets the board plane: the true edge lies anywhere between the
// last board beam and the first through beam, and their middle is where it is expected. Without it,
// the board beams themselves (inside the board by up to one step).
std::vector<BorderPoint> BorderPoints(const std::vector<Gap>& gaps, const PlaneFit& plane,
                                      bool correct_edge_bias);

}  // namespace ringcal::lidar
