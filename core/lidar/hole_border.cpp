#include "lidar/hole_border.h"

#include <algorithm>
#include <cmath>

namespace ringcal::lidar {

std::vector<Gap> FindGaps(const std::vector<Beam>& beams, int scans, const GapOptions& o) {
  std::vector<Gap> gaps;
  for (int scan = 0; scan < scans; ++scan) {
    const auto layers = LayersByAzimuth(beams, scan);
    const double step = EstimateAzimuthStep(layers);
    if (step <= 0) continue;
    for (size_t l = 0; l < layers.size(); ++l) {
      const auto& layer = layers[l];
      for (size_t i = 0; i + 1 < layer.size(); ++i) {
        const Beam* left = layer[i];
        // Walk over beams behind the board (farther by depth_jump) until one is near again.
        size_t j = i + 1;
        while (j < layer.size() && layer[j]->range > left->range + o.depth_jump) ++j;
        if (j >= layer.size()) break;
        const Beam* right = layer[j];
        const int missing =
            static_cast<int>(std::lround((right->azimuth - left->azimuth) / step)) - 1;
        const int through = std::max(static_cast<int>(j - i - 1), missing);
        if (through < 1) continue;
        if (std::abs(right->range - left->range) > o.side_agreement) continue;
        // Through beams are behind both sides; a nearer surface among them (another board
        // between two boards) means this is no hole.
        double nearest_through = INFINITY;
        for (size_t k = i + 1; k < j; ++k)
          nearest_through = std::min(nearest_through, layer[k]->range);
        if (nearest_through < std::max(left->range, right->range) + o.depth_jump) continue;
        Gap g{scan, static_cast<int>(l), left, right, through, static_cast<int>(j - i - 1), step};
        if (!g.SeesThrough() || g.Chord() > o.max_chord) continue;
        g.left_span = g.behind > 0 ? layer[i + 1]->azimuth - left->azimuth : step;
        g.right_span = g.behind > 0 ? right->azimuth - layer[j - 1]->azimuth : step;
        gaps.push_back(g);
        i = j - 1;
      }
    }
  }
  return gaps;
}

std::vector<BorderPoint> BorderPoints(const std::vector<Gap>& gaps, const PlaneFit& plane,
                                      bool correct_edge_bias) {
  std::vector<BorderPoint> out;
  out.reserve(2 * gaps.size());
  auto on_plane = [&](const Beam* b, double shift) {
    const Eigen::Vector3d d = BeamDirection(b->azimuth + shift, b->elevation);
    const double den = plane.normal.dot(d);
    if (std::abs(den) < 1e-9) return b->point;
    return Eigen::Vector3d(-plane.offset / den * d);
  };
  for (const Gap& g : gaps) {
    for (int side = 0; side < 2; ++side) {
      const Beam* b = side == 0 ? g.left : g.right;
      const double toward_hole = side == 0 ? +0.5 * g.left_span : -0.5 * g.right_span;
      BorderPoint p;
      p.point = correct_edge_bias ? on_plane(b, toward_hole) : b->point;
      p.layer = g.layer;
      p.scan = g.scan;
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace ringcal::lidar
