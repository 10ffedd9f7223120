// A hashed grid of cubic cells over lidar points, for neighbourhoods and connected parts in time
// proportional to the number of points. Written here rather than taken from PCL: PCL's Euclidean
// clustering runs a kd-tree radius search per point, which returns thousands of neighbours per
// point at the board's tolerance in a dense (64- to 128-layer, or merged) cloud.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

#include "lidar/beams.h"

namespace ringcal::lidar {

using CellKey = std::array<int64_t, 3>;

struct CellKeyHash {
  size_t operator()(const CellKey& k) const {
    return std::hash<int64_t>()(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
  }
};

inline CellKey CellOf(const Eigen::Vector3d& p, double cell) {
  return {static_cast<int64_t>(std::floor(p.x() / cell)),
          static_cast<int64_t>(std::floor(p.y() / cell)),
          static_cast<int64_t>(std::floor(p.z() / cell))};
}

// Union-find with path halving: which of n items are joined, for the connected parts here and
// the clusterings of gaps and scan-line runs.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  size_t Find(size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void Join(size_t a, size_t b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<size_t> parent_;
};

// The cell and its 26 neighbours.
template <typename Visit>
void ForEachNeighbourCell(const CellKey& k, Visit visit) {
  for (int64_t dx = -1; dx <= 1; ++dx)
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dz = -1; dz <= 1; ++dz) visit(CellKey{k[0] + dx, k[1] + dy, k[2] + dz});
}

// The connected parts of the points at the resolution of a grid of `tolerance` cells: points in
// one cell, or in cells that touch (faces, edges or corners), belong together. So two points
// closer than the tolerance are always in one part, as in Euclidean clustering at that tolerance,
// and parts more than 3.5 x tolerance apart (twice a cell's diagonal) never join. Each part lists
// indices into `points`, largest first.
std::vector<std::vector<size_t>> ConnectedParts(const std::vector<const Beam*>& points,
                                                double tolerance);

}  // namespace ringcal::lidar
