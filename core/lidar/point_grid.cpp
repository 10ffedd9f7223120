#include "lidar/point_grid.h"

#include <algorithm>
#include <unordered_map>

namespace ringcal::lidar {

std::vector<std::vector<size_t>> ConnectedParts(const std::vector<const Beam*>& points,
                                                double tolerance) {
  const double cell = tolerance;
  std::unordered_map<CellKey, size_t, CellKeyHash> cells;  // cell -> its index
  std::vector<size_t> cell_of(points.size());
  std::vector<CellKey> keys;
  for (size_t i = 0; i < points.size(); ++i) {
    const CellKey k = CellOf(points[i]->point, cell);
    auto [it, added] = cells.emplace(k, keys.size());
    if (added) keys.push_back(k);
    cell_of[i] = it->second;
  }
  // Union-find over the occupied cells.
  DisjointSets sets(keys.size());
  for (size_t c = 0; c < keys.size(); ++c)
    ForEachNeighbourCell(keys[c], [&](const CellKey& k) {
      const auto it = cells.find(k);
      if (it != cells.end()) sets.Join(c, it->second);
    });
  std::unordered_map<size_t, size_t> part_of_root;
  std::vector<std::vector<size_t>> parts;
  for (size_t i = 0; i < points.size(); ++i) {
    auto [it, added] = part_of_root.emplace(sets.Find(cell_of[i]), parts.size());
    if (added) parts.emplace_back();
    parts[it->second].push_back(i);
  }
  std::sort(parts.begin(), parts.end(),
            [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return parts;
}

}  // namespace ringcal::lidar
