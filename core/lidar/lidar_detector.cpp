#include "lidar/lidar_detector.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>

namespace ringcal::lidar {

bool LidarDetectionOptions::Check(std::string* why) const {
  auto fail = [&](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  if (!(gaps.depth_jump > 0) || !(gaps.max_chord > 0))
    return fail("gap thresholds must be positive");
  if (!(board.plane_threshold > 0) || !(board.cluster_tolerance > 0))
    return fail("board thresholds must be positive");
  if (min_layers_on_hole < 1) return fail("at least one layer must cross the hole");
  if (!(max_radius_misfit > 0) || !(max_border_rms > 0) || !(robust_scale > 0))
    return fail("fit limits must be positive");
  return true;
}

namespace {

std::string Centimetres(double m) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << m * 100 << " cm";
  return s.str();
}

// The circle of one board candidate, with its verdict.
LidarDetection FitCandidate(const BoardCandidate& board, const TargetSpec& target,
                            const LidarDetectionOptions& o) {
  LidarDetection d;
  for (const Beam* b : board.board) d.board_points.push_back(b->point);
  d.layers_on_hole = board.layers_with_gaps;

  // Expected scatter: the border is only known to within an azimuth step (uniform, so
  // step / sqrt(12)); the board's points scatter along their beams by the range noise.
  double range = board.centre_guess.norm(), step = 0;
  for (const Gap& g : board.gaps) step += g.step / static_cast<double>(board.gaps.size());
  double along2 = 0;
  for (const Eigen::Vector3d& p : d.board_points)
    along2 += std::pow(board.plane.Distance(p) / board.plane.normal.dot(p.normalized()), 2);
  CircleFitOptions fit;
  fit.radius = target.inner_radius;
  fit.border_sigma = std::max(0.002, range * step / std::sqrt(12.0));
  fit.plane_sigma = std::max(0.002, std::sqrt(along2 / static_cast<double>(d.board_points.size())));
  fit.robust_scale = o.robust_scale;

  // The corrected border points sit on the board plane, so they are recomputed once the fit has
  // refined the plane, and the circle fitted again.
  PlaneFit plane = board.plane;
  d.border = BorderPoints(board.gaps, plane, o.correct_edge_bias);
  Eigen::Vector3d start = InitialCentre(d.border, board.gaps, plane, target.inner_radius);
  CircleFitResult r = FitKnownRadiusCircle(d.border, d.board_points, start, plane.normal, fit);
  if (o.correct_edge_bias && r.converged) {
    plane.normal = r.normal;
    plane.offset = -r.normal.dot(r.centre);
    d.border = BorderPoints(board.gaps, plane, true);
    r = FitKnownRadiusCircle(d.border, d.board_points, r.centre, r.normal, fit);
  }
  d.board_plane = plane;
  d.centre = r.centre;
  d.normal = r.normal;
  d.centre_covariance = r.centre_covariance;
  d.normal_covariance = r.normal_covariance;
  d.border_rms = r.border_rms;
  d.free_radius = r.free_radius;
  for (size_t i = 0; i < d.border.size(); ++i) {
    d.border[i].residual = r.residuals[i];
    d.border[i].weight = r.weights[i];
  }

  if (d.layers_on_hole < o.min_layers_on_hole) {
    d.verdict = "only " + std::to_string(d.layers_on_hole) + " layer" +
                (d.layers_on_hole == 1 ? "" : "s") + " cross the hole (" +
                std::to_string(o.min_layers_on_hole) +
                " needed): move the target so that every "
                "layer passes through the hole";
  } else if (std::abs(r.free_radius - target.inner_radius) > o.max_radius_misfit) {
    d.verdict = "radius misfit " + Centimetres(std::abs(r.free_radius - target.inner_radius)) +
                " (the border fits a hole of radius " + Centimetres(r.free_radius) +
                "): wrong target size?";
  } else if (!r.converged) {
    d.verdict = "the circle fit did not converge: " + r.message;
  } else if (r.border_rms > o.max_border_rms) {
    d.verdict = "the border points scatter by " + Centimetres(r.border_rms) +
                " about the circle: a partly hidden hole or stray points";
  } else {
    d.usable = true;
    d.verdict = "ok";
  }
  return d;
}

}  // namespace

LidarDetection DetectLidarTarget(const std::vector<Scan>& scans, const TargetSpec& target,
                                 const LidarDetectionOptions& o) {
  LidarDetection d;
  std::string why;
  if (!o.Check(&why)) {
    d.verdict = "detection options: " + why;
    return d;
  }
  std::vector<Beam> beams;
  for (size_t s = 0; s < scans.size(); ++s) {
    std::string note;
    for (Beam& b : ToBeams(scans[s], static_cast<int>(s), o.layers, &note))
      if (!o.roi || o.roi->Contains(b.point)) beams.push_back(b);
    if (!note.empty()) d.notes.push_back("scan " + std::to_string(s) + ": " + note);
  }
  for (const Beam& b : beams) d.layers = std::max(d.layers, b.layer + 1);
  if (beams.empty()) {
    d.verdict = o.roi ? "no lidar point inside the region of interest" : "the scans hold no point";
    return d;
  }

  GapOptions gap_options = o.gaps;
  // The widest chord is the hole's diameter plus a beam step on each side, stretched by the
  // board's yaw (1 / cos 35 deg): 1.5 diameters leaves room.
  gap_options.max_chord = std::min(gap_options.max_chord, 3.0 * target.inner_radius);
  const std::vector<Gap> gaps = FindGaps(beams, static_cast<int>(scans.size()), gap_options);
  if (gaps.empty()) {
    d.verdict =
        "no hole found: no layer has a gap where beams pass through a board (is the "
        "target in the lidar's view?)";
    return d;
  }
  const double half_diagonal =
      0.5 * std::hypot(target.board_width.value_or(3 * target.outer_radius),
                       target.board_height.value_or(3 * target.outer_radius));
  BoardSearch search = FindBoard(beams, gaps, target.outer_radius, half_diagonal, o.board);
  d.notes.insert(d.notes.end(), search.rejected.begin(), search.rejected.end());
  if (search.candidates.empty()) {
    d.verdict = "no board with a hole found" +
                (search.rejected.empty() ? std::string() : ": " + search.rejected.front());
    return d;
  }
  // Each candidate gets its circle; the target is the usable one whose border fits a hole of the
  // known radius best (a gap between two boards does not).
  std::optional<LidarDetection> best;
  auto score = [&](const LidarDetection& c) {
    return std::abs(c.free_radius - target.inner_radius) + c.border_rms;
  };
  const size_t tried = std::min<size_t>(search.candidates.size(), 3);
  std::vector<Eigen::Vector3d> usable;  // centres of the candidates that pass as the target
  for (size_t i = 0; i < tried; ++i) {
    LidarDetection c = FitCandidate(search.candidates[i], target, o);
    c.layers = d.layers;
    if (c.usable) usable.push_back(c.centre);
    if (!best || (c.usable && !best->usable) ||
        (c.usable == best->usable && score(c) < score(*best))) {
      if (best)
        d.notes.push_back("a hole candidate at " + FormatPoint(best->centre) + ": " +
                          best->verdict);
      best = std::move(c);
    } else {
      d.notes.push_back("a hole candidate at " + FormatPoint(c.centre) + ": " + c.verdict);
    }
  }
  best->notes.insert(best->notes.begin(), d.notes.begin(), d.notes.end());
  // Two holes of the target's radius on two boards: which one is the target, the lidar cannot
  // tell, and a wrong guess pairs the camera's ring with the other board.
  std::vector<Eigen::Vector3d> others;
  for (const Eigen::Vector3d& c : usable)
    if ((c - best->centre).norm() > 2 * target.outer_radius) others.push_back(c);
  if (best->usable && !others.empty()) {
    best->usable = false;
    best->verdict = std::to_string(others.size() + 1) + " boards with a hole of the target's " +
                    "radius in view (at " + FormatPoint(best->centre);
    for (const Eigen::Vector3d& c : others) best->verdict += " and " + FormatPoint(c);
    best->verdict +=
        "): give a lidar region of interest around the target (Pick target in the workbench's 3D "
        "view, or lidar_roi in dataset.yaml)";
  }
  return *best;
}

}  // namespace ringcal::lidar
