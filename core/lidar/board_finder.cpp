#include "lidar/board_finder.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <unordered_map>

#include "lidar/point_grid.h"
#include "lidar/ransac_plane.h"

namespace ringcal::lidar {

namespace {

// m: the search region around a hole candidate reaches this far beyond the board's corners.
constexpr double kRegionMargin = 0.2;
// The fewest points around a hole's gaps, and the fewest of them on one plane, that are looked at
// as a board: fewer are a post, a person's arm, a stray return.
constexpr size_t kMinRegionPoints = 10;
constexpr int kPlaneIterations = 500;  // RANSAC draws for the board's plane around a candidate
// m: board points stay within the half diagonal of the hole's centre but for the range noise
// (3 sigma of 2 cm) and the gaps' centre being a few cm off the ring's.
constexpr double kBoardMargin = 0.1;
// A plane with more of its points than this beyond the board's reach is larger than the board.
constexpr double kBeyondBoardFraction = 0.05;

struct HoleCluster {
  std::vector<Gap> gaps;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int layers = 0;
};

// Single linkage: a gap joins every cluster one of whose gaps' middles is within `tolerance` of
// its own (the chords of one hole stack up layer by layer, and their running mean would lag
// behind on a tall stack).
std::vector<HoleCluster> ClusterGaps(const std::vector<Gap>& gaps, double tolerance) {
  const size_t n = gaps.size();
  DisjointSets sets(n);
  // Neighbours through a grid of `tolerance` cells: every pair within tolerance is in one cell or
  // two adjacent ones.
  std::unordered_map<CellKey, std::vector<size_t>, CellKeyHash> cells;
  std::vector<CellKey> keys(n);
  for (size_t i = 0; i < n; ++i) {
    keys[i] = CellOf(gaps[i].Middle(), tolerance);
    cells[keys[i]].push_back(i);
  }
  for (size_t i = 0; i < n; ++i)
    ForEachNeighbourCell(keys[i], [&](const CellKey& k) {
      const auto it = cells.find(k);
      if (it == cells.end()) return;
      for (size_t j : it->second)
        if (j > i && (gaps[i].Middle() - gaps[j].Middle()).norm() < tolerance) sets.Join(i, j);
    });
  std::unordered_map<size_t, size_t> index;  // root -> cluster
  std::vector<HoleCluster> clusters;
  for (size_t i = 0; i < n; ++i) {
    const size_t root = sets.Find(i);
    auto [it, added] = index.emplace(root, clusters.size());
    if (added) clusters.emplace_back();
    clusters[it->second].gaps.push_back(gaps[i]);
  }
  for (HoleCluster& c : clusters) {
    std::set<int> layers;
    for (const Gap& g : c.gaps) {
      layers.insert(g.layer);
      c.centre += g.Middle();
    }
    c.centre /= static_cast<double>(c.gaps.size());
    c.layers = static_cast<int>(layers.size());
  }
  std::sort(clusters.begin(), clusters.end(), [](const HoleCluster& a, const HoleCluster& b) {
    return a.layers != b.layers ? a.layers > b.layers : a.gaps.size() > b.gaps.size();
  });
  return clusters;
}

}  // namespace

std::string FormatPoint(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.2f, %.2f, %.2f) m", p.x(), p.y(), p.z());
  return buf;
}

PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  PlaneFit plane;
  plane.normal = eig.eigenvectors().col(0);
  if (plane.normal.dot(mean) > 0) plane.normal = -plane.normal;  // toward the lidar
  plane.offset = -plane.normal.dot(mean);
  return plane;
}

BoardSearch FindBoard(const std::vector<Beam>& beams, const std::vector<Gap>& gaps,
                      double outer_radius, double board_half_diagonal,
                      const BoardFinderOptions& o) {
  BoardSearch search;
  const std::vector<HoleCluster> holes = ClusterGaps(gaps, outer_radius);
  int examined = 0;
  for (const HoleCluster& hole : holes) {
    if (examined++ >= o.max_candidates) break;
    const std::string where = "at " + FormatPoint(hole.centre);
    // Points around the hole candidate.
    std::vector<Eigen::Vector3d> region;
    std::vector<const Beam*> region_beams;
    const double radius = board_half_diagonal + kRegionMargin;
    for (const Beam& b : beams) {
      if ((b.point - hole.centre).norm() > radius) continue;
      region.push_back(b.point);
      region_beams.push_back(&b);
    }
    if (region.size() < kMinRegionPoints) {
      search.rejected.push_back("gaps " + where + ": too few points around them");
      continue;
    }
    const auto plane = FindLargestPlane(region, o.plane_threshold, kPlaneIterations);
    if (!plane || plane->inliers.size() < kMinRegionPoints) {
      search.rejected.push_back("gaps " + where + ": no plane around them");
      continue;
    }
    // The board is the connected part of the plane that holds the gaps.
    std::vector<const Beam*> plane_beams;
    for (size_t i : plane->inliers) plane_beams.push_back(region_beams[i]);
    const std::vector<std::vector<size_t>> parts = ConnectedParts(plane_beams, o.cluster_tolerance);
    std::set<const Beam*> sides;
    for (const Gap& g : hole.gaps) sides.insert(g.left), sides.insert(g.right);
    const std::vector<size_t>* board_cluster = nullptr;
    size_t best_sides = 0;
    for (const std::vector<size_t>& c : parts) {
      size_t n = 0;
      for (size_t i : c) n += sides.count(plane_beams[i]);
      if (n > best_sides) best_sides = n, board_cluster = &c;
    }
    if (!board_cluster) {
      search.rejected.push_back("gaps " + where + ": their sides are not on one plane");
      continue;
    }
    BoardCandidate candidate;
    std::vector<Eigen::Vector3d> pts;
    for (size_t i : *board_cluster) {
      candidate.board.push_back(plane_beams[i]);
      pts.push_back(plane_beams[i]->point);
    }
    candidate.plane = FitPlane(pts);
    if (std::abs(candidate.plane.normal.z()) > std::cos(o.max_ground_tilt_deg * M_PI / 180)) {
      search.rejected.push_back("plane " + where + ": horizontal, the ground");
      continue;
    }
    // The search region reaches kRegionMargin beyond the board's corners: a plane whose part
    // fills that margin around the gaps goes on past the board (a wall, or a corner of two).
    size_t beyond = 0;
    for (const auto& p : pts)
      if ((p - hole.centre).norm() > board_half_diagonal + kBoardMargin) ++beyond;
    if (static_cast<double>(beyond) > kBeyondBoardFraction * static_cast<double>(pts.size())) {
      search.rejected.push_back("plane " + where + ": reaches beyond the board (a wall?)");
      continue;
    }
    std::set<int> layers;
    const std::set<const Beam*> on_board(candidate.board.begin(), candidate.board.end());
    for (const Gap& g : hole.gaps) {
      if (!on_board.count(g.left) || !on_board.count(g.right)) continue;
      candidate.gaps.push_back(g);
      layers.insert(g.layer);
    }
    candidate.layers_with_gaps = static_cast<int>(layers.size());
    if (candidate.gaps.empty()) {
      search.rejected.push_back("plane " + where + ": its gaps are not inside the board");
      continue;
    }
    candidate.centre_guess = Eigen::Vector3d::Zero();
    for (const Gap& g : candidate.gaps) candidate.centre_guess += g.Middle();
    candidate.centre_guess /= static_cast<double>(candidate.gaps.size());
    search.candidates.push_back(std::move(candidate));
  }
  std::stable_sort(search.candidates.begin(), search.candidates.end(),
                   [](const BoardCandidate& a, const BoardCandidate& b) {
                     return a.layers_with_gaps != b.layers_with_gaps
                                ? a.layers_with_gaps > b.layers_with_gaps
                                : a.gaps.size() > b.gaps.size();
                   });
  return search;
}

}  // namespace ringcal::lidar
