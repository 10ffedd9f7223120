// The hole's border in a cloud without layers (lidar/dense_hole.h): the board's points and the
// beams that went through its plane, in the plane's coordinates, and the border points taken
// from them for the circle fit.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "lidar/beams.h"
#include "lidar/hole_border.h"

namespace ringcal::lidar {

// The board's points in the plane's coordinates, each moved along its beam onto the plane.
struct InPlane {
  Eigen::Vector3d origin, u, v;
  std::vector<Eigen::Vector2d> q;
};

InPlane Project(const std::vector<const Beam*>& pts, const PlaneFit& plane);

// Where the beams that crossed the board's plane inside the board's outline (the convex hull of
// its points `in.q`) crossed it: those that returned from behind the plane (through a hole) and
// those that returned from in front of it (stopped by something nearer: what looks empty there
// is a shadow).
struct BeamsAcross {
  std::vector<Eigen::Vector2d> through, stopped;
};
BeamsAcross BeamsThrough(const std::vector<Beam>& beams, const PlaneFit& plane, const InPlane& in);

Eigen::Vector2d Mean(const std::vector<Eigen::Vector2d>& q);

// Border points about a hole of radius r centred at c (plane coordinates). Where board points and
// beams through bracket the edge, the middles of those pairs; else, in each of up to 72 directions
// from c, the board point nearest the edge moved toward c by the gap expected between the edge
// and the first point beyond it (for points spread at the density measured just outside the edge
// in that direction), that gap being also its sigma.
struct DenseBorder {
  std::vector<BorderPoint> points;
  double sigma = 0;                   // m, RMS of the points' expected gaps
  int sectors = 0, sectors_seen = 0;  // directions looked in, and with a point (not bracketed)
  bool bracketed = false;
};

DenseBorder BorderAround(const InPlane& in, const std::vector<Eigen::Vector2d>& through,
                         const Eigen::Vector2d& c, double r);

// The hole's radius as the beams bound it about centre c (plane coordinates): at least the
// distance of the farthest beams through, at most that of the nearest board points, a few of each
// left out as stray returns. Unbiased where the border points of the density model are not (they
// sit outside the edge between a rosette's far-apart tracks). Nullopt with too few of either.
std::optional<std::pair<double, double>> RadiusBounds(const std::vector<Eigen::Vector2d>& board,
                                                      const std::vector<Eigen::Vector2d>& through,
                                                      const Eigen::Vector2d& c);

}  // namespace ringcal::lidar
