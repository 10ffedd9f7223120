#include "lidar/plain_board.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "lidar/board_finder.h"
#include "lidar/dark_returns.h"
#include "lidar/hole_verdicts.h"
#include "lidar/point_grid.h"
#include "lidar/ransac_plane.h"

namespace ringcal::lidar {

bool PlainBoardOptions::Check(std::string* why) const {
  if (range_jump > 0 && range_jump_fraction >= 0 && plane_threshold > 0 && size_tolerance >= 0 &&
      size_tolerance < 1 && min_points >= 3 && min_layers >= 2 && max_edge_rms > 0)
    return true;
  if (why) *why = "plain-board options out of range";
  return false;
}

namespace {

// Runs of a layer between range jumps: the beams of one object along one scan line.
struct Run {
  int scan = 0, layer = 0;
  size_t first = 0, last = 0;  // indices into the layer's beams, inclusive
};

// RANSAC iterations on a cluster: a board holding a third of its cluster's points is drawn with
// chance 1 - (1 - 1/27)^200 > 0.999.
constexpr int kRansacIterations = 200;
// Flat things looked for in one cluster, largest first: the board, and the floor or the wall it
// touches, and one more.
constexpr int kPlanesPerCluster = 3;
// Board points given to the rectangle fit as "inside" (evenly taken): enough to hold it.
constexpr size_t kInsidePoints = 300;
// m: parts of a cluster's flat points this close are one flat thing: 1.5 times a VLP-16's layer
// spacing (2 deg) at 5 m. Boards beyond some 7 m, or lidars with wider spacing, may fall apart.
constexpr double kPartTolerance = 1.5 * 5.0 * 2 * M_PI / 180;
// Azimuth steps between a board's last beam and the layer's next one beyond which a return was
// lost there (the beam beyond the edge went unanswered): more than one step and a half, which
// the azimuths' own jitter never makes.
constexpr double kLostBeamSteps = 1.5;
// deg: the azimuth step taken when the scans give none (a single beam a layer): a VLP-16's at
// 10 Hz.
constexpr double kFallbackAzimuthStepDeg = 0.2;
// Up to one layer step of a board's top and bottom is not seen, and a tenth more for the range
// noise: the board's extent the layers can show falls short of the board by that much.
constexpr double kUnseenLayerSteps = 1.1;
// Azimuth steps without a return that split a layer into two runs: a few lost returns on one
// object, as on a dark print, keep it one run.
constexpr double kRunSplitSteps = 4.0;
// Runs of neighbouring layers are one object where their azimuths overlap, or miss each other by
// at most kRunOverlapSteps, and their ranges there differ by less than kRunJoinJumps range jumps
// (a board tilted toward the layers changes range between them).
constexpr double kRunOverlapSteps = 2.0;
constexpr double kRunJoinJumps = 2.0;
// A flat thing shorter along its longest side than this share of the board's shorter side is no
// board seen whole or in part.
constexpr double kMinMajorShare = 0.5;

}  // namespace

std::vector<PlainBoardDetection> FindPlainBoards(const std::vector<Beam>& beams, int scans,
                                                 const TargetSpec& target,
                                                 const PlainBoardOptions& o) {
  std::vector<PlainBoardDetection> out;
  const double width = target.board_width.value_or(0), height = target.board_height.value_or(0);
  const double diagonal = std::hypot(width, height), shorter = std::min(width, height);
  auto jump = [&](double range) { return o.range_jump + o.range_jump_fraction * range; };

  // Layers of every scan in azimuth order, and the runs along them.
  std::vector<std::vector<std::vector<const Beam*>>> layers(static_cast<size_t>(scans));
  std::vector<Run> runs;
  double step = 0;
  for (int s = 0; s < scans; ++s) {
    layers[s] = LayersByAzimuth(beams, s);
    if (step == 0) step = EstimateAzimuthStep(layers[s]);
  }
  if (step <= 0) step = kFallbackAzimuthStepDeg * M_PI / 180;
  int layer_count = 0;
  for (const Beam& b : beams) layer_count = std::max(layer_count, b.layer + 1);
  for (int s = 0; s < scans; ++s)
    for (size_t l = 0; l < layers[s].size(); ++l) {
      const auto& line = layers[s][l];
      for (size_t i = 0; i < line.size(); ++i) {
        const bool split = i == 0 ||
                           std::abs(line[i]->range - line[i - 1]->range) > jump(line[i]->range) ||
                           line[i]->azimuth - line[i - 1]->azimuth > kRunSplitSteps * step;
        if (split) runs.push_back({s, static_cast<int>(l), i, i});
        runs.back().last = i;
      }
    }
  // The layers in elevation order (a layer field need not count from the lowest).
  std::vector<double> elevation(static_cast<size_t>(layer_count), 0.0);
  std::vector<int> count(static_cast<size_t>(layer_count), 0);
  for (const Beam& b : beams)
    if (b.layer >= 0) elevation[b.layer] += b.elevation, ++count[b.layer];
  std::vector<int> order(static_cast<size_t>(layer_count));
  std::iota(order.begin(), order.end(), 0);
  for (int l = 0; l < layer_count; ++l) elevation[l] /= std::max(1, count[l]);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return elevation[a] < elevation[b]; });
  std::vector<int> rank(static_cast<size_t>(layer_count));
  for (int r = 0; r < layer_count; ++r) rank[order[r]] = r;
  // The fan of layers: its height and its widest step between neighbouring layers, rad.
  double widest_gap = 0;
  for (int r = 1; r < layer_count; ++r)
    widest_gap = std::max(widest_gap, elevation[order[r]] - elevation[order[r - 1]]);
  const double fan = layer_count > 0 ? elevation[order.back()] - elevation[order.front()] : 0.0;

  // Runs that overlap in azimuth on the same or a neighbouring layer, at ranges that agree where
  // they overlap, are one object.
  std::map<int, std::vector<size_t>> by_rank;
  for (size_t i = 0; i < runs.size(); ++i) by_rank[rank[runs[i].layer]].push_back(i);
  auto beam = [&](const Run& r, size_t i) { return layers[r.scan][r.layer][i]; };
  auto range_at = [&](const Run& r, double azimuth) {
    const auto& line = layers[r.scan][r.layer];
    const auto it = std::lower_bound(line.begin() + static_cast<long>(r.first),
                                     line.begin() + static_cast<long>(r.last) + 1, azimuth,
                                     [](const Beam* b, double a) { return b->azimuth < a; });
    const size_t i = std::min(static_cast<size_t>(it - line.begin()), r.last);
    return line[i]->range;
  };
  DisjointSets join(runs.size());
  for (const auto& [r, here] : by_rank) {
    for (int dr = 0; dr <= 1; ++dr) {
      const auto there = by_rank.find(r + dr);
      if (there == by_rank.end()) continue;
      for (size_t a : here)
        for (size_t b : there->second) {
          if (a == b || (dr == 0 && runs[a].scan == runs[b].scan)) continue;
          const Run &ra = runs[a], &rb = runs[b];
          const double lo = std::max(beam(ra, ra.first)->azimuth, beam(rb, rb.first)->azimuth);
          const double hi = std::min(beam(ra, ra.last)->azimuth, beam(rb, rb.last)->azimuth);
          if (hi < lo - kRunOverlapSteps * step) continue;
          const double mid = (lo + hi) / 2, ref = range_at(ra, mid);
          if (std::abs(ref - range_at(rb, mid)) < kRunJoinJumps * jump(ref)) join.Join(a, b);
        }
    }
  }
  std::map<size_t, std::vector<size_t>> clusters;
  for (size_t i = 0; i < runs.size(); ++i) clusters[join.Find(i)].push_back(i);

  for (const auto& [root, members] : clusters) {
    std::vector<const Beam*> points;
    std::vector<int> ranks;
    for (size_t m : members) {
      for (size_t i = runs[m].first; i <= runs[m].last; ++i) points.push_back(beam(runs[m], i));
      ranks.push_back(rank[runs[m].layer]);
    }
    std::sort(ranks.begin(), ranks.end());
    ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
    if (static_cast<int>(points.size()) < o.min_points ||
        static_cast<int>(ranks.size()) < o.min_layers)
      continue;
    // The cluster's flat things, largest first: a board touching the floor or a wall is one
    // cluster with them.
    std::vector<std::vector<const Beam*>> flats;
    for (int k = 0; k < kPlanesPerCluster; ++k) {
      std::vector<Eigen::Vector3d> xyz;
      for (const Beam* b : points) xyz.push_back(b->point);
      const auto ransac = FindLargestPlane(xyz, o.plane_threshold, kRansacIterations);
      if (!ransac || static_cast<int>(ransac->inliers.size()) < o.min_points) break;
      std::vector<bool> taken(points.size(), false);
      std::vector<const Beam*>& flat = flats.emplace_back();
      for (size_t i : ransac->inliers) flat.push_back(points[i]), taken[i] = true;
      std::vector<const Beam*> rest;
      for (size_t i = 0; i < points.size(); ++i)
        if (!taken[i]) rest.push_back(points[i]);
      points = std::move(rest);
      if (static_cast<int>(points.size()) < o.min_points) break;
    }
    for (const std::vector<const Beam*>& flat : flats)
      for (const std::vector<size_t>& part : ConnectedParts(flat, kPartTolerance)) {
        if (static_cast<int>(part.size()) < o.min_points) continue;
        PlainBoardDetection d;
        // The plane from the bright returns: the dark print's read long.
        std::vector<float> intensities;
        for (size_t i : part) intensities.push_back(flat[i]->intensity);
        const std::vector<size_t> bright = BrightReturns(intensities);
        for (size_t k : bright) d.board_points.push_back(flat[part[k]]->point);
        d.dark_returns = static_cast<int>(part.size() - bright.size());
        d.plane = FitPlane(d.board_points);
        const double tilt = std::acos(std::min(1.0, std::abs(d.plane.normal.z())));
        if (tilt < o.max_ground_tilt_deg * M_PI / 180) continue;  // floor, table top, ceiling
        // Extents along the flat part's principal axes in its plane.
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& p : d.board_points)
          mean += p / static_cast<double>(d.board_points.size());
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const Eigen::Vector3d& p : d.board_points) cov += (p - mean) * (p - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
        for (const Eigen::Vector3d& p : d.board_points)
          for (int a = 0; a < 2; ++a) {
            const double s = eig.eigenvectors().col(2 - a).dot(p - mean);
            lo[a] = std::min(lo[a], s), hi[a] = std::max(hi[a], s);
          }
        const double major = hi[0] - lo[0], minor = hi[1] - lo[1];
        double scatter = 0;
        for (const Eigen::Vector3d& p : d.board_points) scatter += std::pow(d.plane.Distance(p), 2);
        const double n = static_cast<double>(d.board_points.size());
        d.normal_sigma =
            std::sqrt(scatter / std::max(1.0, n - 3) / std::max(eig.eigenvalues()(1), 1e-12));
        // Layers sample the board: kUnseenLayerSteps of it is not seen at its top and bottom, and a
        // fan lower than the board sees a band of it only.
        const double spacing = mean.norm() * kUnseenLayerSteps * widest_gap;
        const double seen = std::min(shorter, mean.norm() * fan);
        if (major > (1 + o.size_tolerance) * diagonal + spacing ||
            minor < (1 - o.size_tolerance) * seen - 2 * spacing || major < kMinMajorShare * shorter)
          continue;

        // Edge points: each layer's first and last beam on the board, when what lies beyond is
        // farther (or nothing returned), moved out by half the way to the next beam.
        std::map<std::pair<int, int>, std::vector<const Beam*>> lines;
        for (size_t i : part) lines[{flat[i]->scan, flat[i]->layer}].push_back(flat[i]);
        std::vector<int> on_board;
        for (auto& [key, line] : lines) {
          std::sort(line.begin(), line.end(),
                    [](const Beam* a, const Beam* b) { return a->azimuth < b->azimuth; });
          on_board.push_back(rank[key.second]);
          const auto& all = layers[key.first][key.second];
          for (int side = 0; side < 2; ++side) {
            const Beam* end = side == 0 ? line.front() : line.back();
            const auto it =
                std::lower_bound(all.begin(), all.end(), end->azimuth,
                                 [](const Beam* b, double a) { return b->azimuth < a; });
            const long at = it - all.begin();
            const long next = side == 0 ? at - 1 : at + 1;
            double azimuth = end->azimuth + (side == 0 ? -step : step) / 2;
            if (next >= 0 && next < static_cast<long>(all.size())) {
              const Beam* beyond = all[static_cast<size_t>(next)];
              const bool lost = std::abs(beyond->azimuth - end->azimuth) > kLostBeamSteps * step;
              if (!lost && beyond->range < end->range + jump(end->range)) continue;  // hidden
              if (!lost) azimuth = (beyond->azimuth + end->azimuth) / 2;
            }
            if (!o.correct_edge_bias) azimuth = end->azimuth;
            const Eigen::Vector3d dir = BeamDirection(azimuth, end->elevation);
            const double along = d.plane.normal.dot(dir);
            if (std::abs(along) < 1e-6) continue;
            d.edge_points.push_back(-d.plane.offset / along * dir);
            d.edge_layers.push_back(end->layer);
          }
        }
        std::sort(on_board.begin(), on_board.end());
        on_board.erase(std::unique(on_board.begin(), on_board.end()), on_board.end());
        d.layers_on_board = static_cast<int>(on_board.size());
        std::vector<Eigen::Vector3d> inside;
        const size_t every = (d.board_points.size() + kInsidePoints - 1) / kInsidePoints;
        for (size_t i = 0; i < d.board_points.size(); i += every)
          inside.push_back(d.board_points[i] -
                           d.plane.Distance(d.board_points[i]) * d.plane.normal);
        d.rectangle = FitBoardRectangle(d.plane, d.edge_points, inside, width, height);
        d.score = d.rectangle.usable ? d.rectangle.edge_rms : INFINITY;
        if (d.layers_on_board < o.min_layers) {
          d.Refuse(ReasonCode::kTooFewLayers, "only " + std::to_string(d.layers_on_board) +
                                                  " layers cross the board (" +
                                                  std::to_string(o.min_layers) + " needed)");
        } else if (!d.rectangle.usable) {
          d.Refuse(ReasonCode::kTooFewPoints, "too few edge points to place the board's rectangle");
        } else if (d.rectangle.edge_rms > o.max_edge_rms) {
          d.Refuse(ReasonCode::kSizeMisfit, "its edges lie " + Centimetres(d.rectangle.edge_rms) +
                                                " RMS off a " + Centimetres(width) + " x " +
                                                Centimetres(height) + " rectangle (at most " +
                                                Centimetres(o.max_edge_rms) + ")");
        } else {
          d.Accept();
        }
        out.push_back(std::move(d));
      }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PlainBoardDetection& a, const PlainBoardDetection& b) {
                     if (a.usable != b.usable) return a.usable;
                     return a.score < b.score;
                   });
  return out;
}

}  // namespace ringcal::lidar
