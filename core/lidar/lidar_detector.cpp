#include "lidar/lidar_detector.h"

#include "common/input_limits.h"
#include "common/option_check.h"

#include "lidar/dark_returns.h"
#include "lidar/dense_hole.h"
#include "lidar/hole_verdicts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <set>

namespace ringcal::lidar {

bool LidarDetectionOptions::Check(std::string* why) const {
  return OptionAbove(why, "depth_jump", gaps.depth_jump, 0) &&
         OptionAbove(why, "max_chord", gaps.max_chord, 0) &&
         OptionAbove(why, "plane_threshold", board.plane_threshold, 0) &&
         OptionAbove(why, "cluster_tolerance", board.cluster_tolerance, 0) &&
         OptionIn(why, "min_layers_on_hole", min_layers_on_hole, kFewestLayersOnHole,
                  kMaxLidarLayers) &&
         OptionIn(why, "max_radius_misfit", max_radius_misfit, kMinToleranceM, kMaxToleranceM) &&
         OptionIn(why, "max_border_rms", max_border_rms, kMinToleranceM, kMaxToleranceM) &&
         OptionAbove(why, "robust_scale", robust_scale, 0);
}

namespace {

// A border point's error along its layer is uniform over about one azimuth step, so it stays
// within sqrt(3) sigma of the edge; one beyond 4 sigma is not sampling error. The floor (m) is for
// what the border sigma leaves out: the plane's error and the range noise of the board beams.
constexpr double kOffBorderSigmas = 4.0;
// The most the lidar's spot may shrink the hole it sees, as a share of its radius: a spot that
// large would hide the hole from any range it can be seen at.
constexpr double kMaxSpotShrinkShare = 0.5;
constexpr double kOffBorderFloor = 0.01;
constexpr int kOffBorderRounds = 2;  // fits with gaps left out; one is nearly always enough

// The detection's board points, bright and dark (LidarDetection::board_dark).
void SplitByDark(const LidarDetection& d, std::vector<Eigen::Vector3d>* bright,
                 std::vector<Eigen::Vector3d>* dark) {
  for (size_t k = 0; k < d.board_points.size(); ++k)
    (k < d.board_dark.size() && d.board_dark[k] ? dark : bright)->push_back(d.board_points[k]);
}

// A circle fit's circle, its uncertainty and its border points' residuals and weights into *d.
void TakeCircle(const CircleFitResult& r, LidarDetection* d) {
  d->centre = r.centre;
  d->normal = r.normal;
  d->centre_covariance = r.centre_covariance;
  d->normal_covariance = r.normal_covariance;
  d->border_rms = r.border_rms;
  d->apparent_radius = r.apparent_radius;
  for (size_t i = 0; i < d->border.size(); ++i) {
    d->border[i].residual = r.residuals[i];
    d->border[i].weight = r.weights[i];
  }
}

// The circle of one board candidate, with its verdict.
LidarDetection FitCandidate(const BoardCandidate& board, const TargetSpec& target,
                            const LidarDetectionOptions& o) {
  LidarDetection d;
  for (const Beam* b : board.board) d.board_points.push_back(b->point);
  // The black ring's returns are read long, as a chessboard's black squares are
  // (lidar/dark_returns.h): the fit gives them a range bias of their own.
  std::vector<float> intensities;
  for (const Beam* b : board.board) intensities.push_back(b->intensity);
  d.board_dark.assign(d.board_points.size(), true);
  for (size_t k : BrightReturns(intensities)) d.board_dark[k] = false;
  std::vector<Eigen::Vector3d> bright, dark;
  SplitByDark(d, &bright, &dark);

  // Expected scatter: the border is only known to within an azimuth step (uniform, so
  // step / sqrt(12)); the board's points scatter along their beams by the range noise.
  double range = board.centre_guess.norm(), step = 0;
  for (const Gap& g : board.gaps) step += g.step / static_cast<double>(board.gaps.size());
  CircleFitOptions fit;
  fit.radius = target.inner_radius;
  fit.border_sigma = std::max(kMinFitSigma, range * step / std::sqrt(12.0));
  fit.plane_sigma = AlongBeamPlaneSigma(bright, board.plane);
  fit.robust_scale = o.robust_scale;
  // The lidar's spot shrinks the hole it sees (kMaxSpotHalfAngle), never by half the radius at any
  // range a hole can be seen from. The radius is held at the target's here; lidar/lidar_spot.h
  // frees it down to this limit when the poses together show a spot.
  const double spot_limit =
      std::min(kMaxSpotHalfAngle * range, kMaxSpotShrinkShare * target.inner_radius);
  const std::vector<Eigen::Vector3d> plane_points = PlanePointsForFit(bright);
  const std::vector<Eigen::Vector3d> dark_points = PlanePointsForFit(dark);

  // The corrected border points sit on the board plane, so they are recomputed once the fit has
  // refined the plane, and the circle fitted again. Gaps whose ends lie off the fitted circle (a
  // beam lost on the board, a stray return beside the hole) are not the hole's border: they are
  // left out and the circle fitted again.
  std::vector<Gap> gaps = board.gaps;
  const double off_border = std::max(kOffBorderFloor, kOffBorderSigmas * fit.border_sigma);
  PlaneFit plane;
  CircleFitResult r;
  for (int round = 0; round <= kOffBorderRounds; ++round) {
    plane = board.plane;
    d.border = BorderPoints(gaps, plane, o.correct_edge_bias);
    Eigen::Vector3d start = InitialCentre(d.border, gaps, plane, target.inner_radius, plane_points);
    // With the edge-bias correction a second fit follows, and only it needs the uncertainty.
    CircleFitOptions first = fit;
    first.uncertainty = !o.correct_edge_bias;
    r = FitKnownRadiusCircle(d.border, plane_points, start, plane.normal, first, dark_points);
    // A first fit that fails is the last: it needs the free-radius check after all (a wrong
    // radius in the manifest is what keeps it from converging).
    if (!r.usable && !first.uncertainty)
      r = FitKnownRadiusCircle(d.border, plane_points, start, plane.normal, fit, dark_points);
    if (o.correct_edge_bias && r.usable) {
      plane.normal = r.normal;
      plane.offset = -r.normal.dot(r.centre);
      d.border = BorderPoints(gaps, plane, true);
      r = FitKnownRadiusCircle(d.border, plane_points, r.centre, r.normal, fit, dark_points);
    }
    if (round == kOffBorderRounds || !r.usable) break;
    std::vector<Gap> on_border;
    for (size_t k = 0; k < gaps.size(); ++k)
      if (std::max(r.residuals[2 * k], r.residuals[2 * k + 1]) <= off_border)
        on_border.push_back(gaps[k]);
    // A lost beam or a stray return leaves a gap or two off the circle; when most of the border
    // is off it, or too few layers would be left, it is the circle that is wrong (a wrong target
    // size in the manifest): the gaps stay, and the radius check tells it.
    std::set<int> layers_left;
    for (const Gap& g : on_border) layers_left.insert(g.layer);
    if (on_border.size() == gaps.size() || 2 * on_border.size() < gaps.size() ||
        static_cast<int>(layers_left.size()) < o.min_layers_on_hole)
      break;
    d.notes.push_back(std::to_string(gaps.size() - on_border.size()) +
                      " gap(s) off the hole's border left out (more than " +
                      Centimetres(off_border) + " from the circle)");
    gaps = std::move(on_border);
  }
  std::set<int> layers;
  for (const Gap& g : gaps) layers.insert(g.layer);
  d.layers_on_hole = static_cast<int>(layers.size());
  d.board_plane = plane;
  TakeCircle(r, &d);
  d.free_radius = r.free_radius;
  d.free_radius_sigma = r.free_radius_sigma;
  d.circle_fit = fit;
  d.circle_fit.max_spot_shrink = spot_limit;

  if (d.layers_on_hole < o.min_layers_on_hole) {
    d.Refuse(ReasonCode::kTooFewLayers,
             "only " + std::to_string(d.layers_on_hole) + " layer" +
                 (d.layers_on_hole == 1 ? " crosses" : "s cross") + " the hole (" +
                 std::to_string(o.min_layers_on_hole) +
                 " needed): move or tilt the target so that more layers pass through the hole");
  } else if (const Verdict circle = CircleVerdict(r, target, o, o.max_border_rms); !circle.usable) {
    d.RefuseAs(circle);
  } else {
    d.Accept();
  }
  return d;
}

}  // namespace

bool RefitLidarCircle(LidarDetection* d, bool spot) {
  if (d->circle_fit.max_spot_shrink <= 0 || d->border.empty()) return false;
  if (!spot && !d->spot_fitted) return true;  // the detector's own fit is that one
  std::vector<Eigen::Vector3d> bright, dark;
  SplitByDark(*d, &bright, &dark);
  CircleFitOptions fit = d->circle_fit;
  if (!spot) fit.max_spot_shrink = 0;
  const CircleFitResult r = FitKnownRadiusCircle(d->border, PlanePointsForFit(bright), d->centre,
                                                 d->normal, fit, PlanePointsForFit(dark));
  if (!r.usable) return false;
  TakeCircle(r, d);
  d->spot_fitted = spot;
  return true;
}

LidarDetection DetectLidarTarget(const std::vector<Scan>& scans, const TargetSpec& target,
                                 const LidarDetectionOptions& o) {
  LidarDetection d;
  std::string why;
  if (!o.Check(&why)) {
    d.Refuse(ReasonCode::kBadOptions, "detection options: " + why);
    return d;
  }
  std::vector<Beam> beams;
  size_t total = 0;
  for (const Scan& scan : scans) total += scan.points.size();
  beams.reserve(total);
  for (size_t s = 0; s < scans.size(); ++s) {
    std::string note;
    std::function<bool(const Eigen::Vector3d&)> inside;
    if (o.roi)
      inside = [&](const Eigen::Vector3d& p) { return o.roi->Contains(p.x(), p.y(), p.z()); };
    AppendBeams(scans[s], static_cast<int>(s), o.layers, &note, inside, &beams);
    if (!note.empty()) d.notes.push_back("scan " + std::to_string(s) + ": " + note);
  }
  for (const Beam& b : beams) d.layers = std::max(d.layers, b.layer + 1);
  if (beams.empty()) {
    if (o.roi)
      d.Refuse(ReasonCode::kRegionEmpty, "no lidar point inside the region of interest");
    else
      d.Refuse(ReasonCode::kTooFewPoints, "the scans hold no point");
    return d;
  }
  const bool layerless =
      std::any_of(beams.begin(), beams.end(), [](const Beam& b) { return b.layer < 0; });
  if (layerless || d.layers > kMaxLayers) {
    // A non-repetitive lidar: no layers to follow, the hole is the empty disc in the board.
    LidarDetection dense = DetectDenseHole(beams, target, o);
    dense.notes.insert(dense.notes.begin(), d.notes.begin(), d.notes.end());
    return dense;
  }

  GapOptions gap_options = o.gaps;
  // The widest chord is the hole's diameter plus a beam step on each side, stretched by the
  // board's yaw (1 / cos 35 deg): 1.5 diameters (3 radii) leaves room.
  constexpr double kMaxChordPerRadius = 3.0;
  gap_options.max_chord = std::min(gap_options.max_chord, kMaxChordPerRadius * target.inner_radius);
  const std::vector<Gap> gaps = FindGaps(beams, static_cast<int>(scans.size()), gap_options);
  if (gaps.empty()) {
    d.Refuse(ReasonCode::kNoTarget,
             "no hole found: no layer has a gap where beams pass through a board (is the "
             "target in the lidar's view?)");
    return d;
  }
  const double half_diagonal = BoardHalfDiagonal(target);
  BoardSearch search = FindBoard(beams, gaps, target.outer_radius, half_diagonal, o.board);
  d.notes.insert(d.notes.end(), search.rejected.begin(), search.rejected.end());
  if (search.candidates.empty()) {
    d.Refuse(ReasonCode::kNoTarget,
             "no board with a hole found" +
                 (search.rejected.empty() ? std::string() : ": " + search.rejected.front()));
    return d;
  }
  // Each candidate gets its circle; the target is the usable one whose border fits a hole of the
  // known radius best (a gap between two boards does not).
  std::optional<LidarDetection> best;
  auto score = [&](const LidarDetection& c) {
    return std::abs(c.free_radius - target.inner_radius) + c.border_rms;
  };
  // A circle fit each, best first: three let a gap between boards or another hole ranked above
  // the target be passed over, at a third of the cost of all the finder examined.
  constexpr size_t kCandidatesFitted = 3;
  const size_t tried = std::min(search.candidates.size(), kCandidatesFitted);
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
  RefuseASecondHole(usable, target, &*best);
  return *best;
}

}  // namespace ringcal::lidar
