#include "lidar/dense_hole.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "lidar/circle_fit.h"
#include "lidar/dense_border.h"
#include "lidar/hole_posterior.h"
#include "lidar/hole_verdicts.h"
#include "lidar/point_grid.h"
#include "lidar/ransac_plane.h"

namespace ringcal::lidar {

namespace {

constexpr int kMaxPlanes = 6;  // planes peeled off the cloud: wall, ground, board...
constexpr size_t kMaxPlaneSearchPoints = 20000;  // points the RANSAC samples (all are then tested)
constexpr int kPlaneIterations = 300;            // RANSAC draws for each plane
constexpr int kMinPlanePoints = 50;              // a smaller plane is no board
// m: parts of a plane join across gaps of this much: several times a rosette's point spacing on a
// board at 8 m (3 cm at 0.1 s), less than a board's usual distance from the ground.
constexpr double kPartTolerance = 0.15;
// A board part's reach (the farthest of its points from their mean) against the board's half
// diagonal: a board seen whole reaches it, one cut by the field of view or thinly swept a part of
// it; more than kMaxReach of it (plus kReachMargin m for the range noise) is a wall. Parts beyond
// kReportedReach are walls and ground, too plain to list among the candidates turned down.
constexpr double kMaxReach = 1.3;
constexpr double kReachMargin = 0.1;
constexpr double kMinReach = 0.5;
constexpr double kReportedReach = 3.0;
constexpr double kGridCell = 0.01;   // m, the occupancy grid in the board plane
constexpr int kMaxGridCells = 1000;  // per side (10 m): a larger "board" is not one
// The centre's posterior (lidar/hole_posterior.h) is taken first over kWideHalfWidth each way
// in kWideStep steps (more than the radius: an empty place that is the hole and an unswept part
// of the board together leaves the centre anywhere in it), then kPosteriorHalfWidth each way in
// kPosteriorStep steps about that mean.
constexpr double kWideHalfWidth = 0.25;       // m
constexpr double kWideStep = 0.01;            // m
constexpr double kPosteriorHalfWidth = 0.06;  // m
constexpr double kPosteriorStep = 0.002;      // m
// m: a centre less well known than this (1-sigma, worst direction) is not used: too few points
// were integrated around the hole's edge.
constexpr double kMaxCentreSigma = 0.01;
// A hole has board points within kSideBand (m) beyond its edge on every side (of kSides around
// it; one may be missing where the field of view cuts the board).
constexpr int kSides = 8;
constexpr double kSideBand = 0.15;
// The border points' scatter is refused beyond this many of their expected gaps (an exponential
// gap less its mean has that mean as its sigma).
constexpr double kScatterSigmas = 2.5;
constexpr double kMinEmptyFraction = 0.6;  // the empty disc found is at least this share of r
constexpr int kBorderRounds = 2;           // border points again from the fitted centre
// Beams through the disc that show it is a hole even where the board points beyond its edge do
// not close round it (a rosette's tracks cross the board far apart): one track across the hole
// gives dozens, stray returns a few. As many stopped in front of the disc show a shadow instead.
constexpr int kMinThroughBeams = 10;

PlaneFit PlaneOf(const std::vector<const Beam*>& pts) {
  std::vector<Eigen::Vector3d> p;
  for (const Beam* b : pts) p.push_back(b->point);
  return FitPlane(p);
}

// The largest plane among the points (RANSAC on at most kMaxPlaneSearchPoints of them).
std::optional<PlaneFit> LargestPlane(const std::vector<const Beam*>& pts, double threshold) {
  std::vector<Eigen::Vector3d> sample;
  const size_t stride = pts.size() / kMaxPlaneSearchPoints + 1;
  for (size_t i = 0; i < pts.size(); i += stride) sample.push_back(pts[i]->point);
  const auto found = FindLargestPlane(sample, threshold, kPlaneIterations);
  if (!found) return std::nullopt;
  PlaneFit plane;
  plane.normal = found->normal;
  plane.offset = found->offset;
  if (plane.offset < 0) plane.normal = -plane.normal, plane.offset = -plane.offset;
  return plane;
}

// Board-sized, upright parts of the cloud's planes.
std::vector<std::vector<const Beam*>> BoardParts(const std::vector<Beam>& beams,
                                                 double half_diagonal, const BoardFinderOptions& o,
                                                 std::vector<std::string>* rejected) {
  std::vector<const Beam*> rest;
  for (const Beam& b : beams) rest.push_back(&b);
  std::vector<std::vector<const Beam*>> boards;
  for (int k = 0; k < kMaxPlanes && static_cast<int>(rest.size()) >= kMinPlanePoints; ++k) {
    const auto plane = LargestPlane(rest, o.plane_threshold);
    if (!plane) break;
    std::vector<const Beam*> on, off;
    for (const Beam* b : rest)
      (std::abs(plane->Distance(b->point)) < o.plane_threshold ? on : off).push_back(b);
    rest = std::move(off);
    if (static_cast<int>(on.size()) < kMinPlanePoints) break;
    for (const std::vector<size_t>& part : ConnectedParts(on, kPartTolerance)) {
      if (static_cast<int>(part.size()) < kMinPlanePoints) break;  // largest first
      std::vector<const Beam*> pts;
      for (size_t i : part) pts.push_back(on[i]);
      const PlaneFit p = PlaneOf(pts);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Beam* b : pts) mean += b->point / static_cast<double>(pts.size());
      double reach = 0;
      for (const Beam* b : pts) reach = std::max(reach, (b->point - mean).norm());
      if (std::abs(p.normal.z()) > std::cos(o.max_ground_tilt_deg * M_PI / 180)) continue;
      if (reach > kMaxReach * half_diagonal + kReachMargin || reach < kMinReach * half_diagonal) {
        if (reach < kReportedReach * half_diagonal)
          rejected->push_back("plane at " + FormatPoint(mean) + ": " + Centimetres(reach) +
                              " from its middle to its edge, not the board's size");
        continue;
      }
      boards.push_back(std::move(pts));
    }
  }
  return boards;
}

// The centre of the largest empty disc inside the points' hull, and its radius (m).
std::optional<std::pair<Eigen::Vector2d, double>> EmptiestPlace(
    const std::vector<Eigen::Vector2d>& q) {
  Eigen::Vector2d lo = q.front(), hi = q.front();
  for (const auto& p : q) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / kGridCell)) + 1;
  const int h = static_cast<int>(std::ceil((hi.y() - lo.y()) / kGridCell)) + 1;
  if (w > kMaxGridCells || h > kMaxGridCells || w < 3 || h < 3) return std::nullopt;
  std::vector<cv::Point> cells;
  for (const auto& p : q)
    cells.emplace_back(static_cast<int>((p.x() - lo.x()) / kGridCell),
                       static_cast<int>((p.y() - lo.y()) / kGridCell));
  std::vector<cv::Point> hull;
  cv::convexHull(cells, hull);
  cv::Mat empty = cv::Mat::zeros(h, w, CV_8U);
  cv::fillConvexPoly(empty, hull, cv::Scalar(255));
  for (const cv::Point& c : cells) empty.at<uint8_t>(c) = 0;
  cv::Mat distance;
  cv::distanceTransform(empty, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(distance, nullptr, &best, nullptr, &at);
  return std::make_pair(
      Eigen::Vector2d(lo.x() + (at.x + 0.5) * kGridCell, lo.y() + (at.y + 0.5) * kGridCell),
      best * kGridCell);
}

std::string EdgeSeen(const DenseBorder& border) {
  if (border.bracketed)
    return "the edge is seen between board and beams through at " +
           std::to_string(border.points.size()) + " places";
  return "the edge is seen in " + std::to_string(border.sectors_seen) + " of " +
         std::to_string(border.sectors) + " directions";
}

LidarDetection FitBoard(const std::vector<const Beam*>& pts, const std::vector<Beam>& beams,
                        const TargetSpec& target, const LidarDetectionOptions& o) {
  LidarDetection d;
  for (const Beam* b : pts) d.board_points.push_back(b->point);
  const double r = target.inner_radius;
  PlaneFit plane = PlaneOf(pts);
  InPlane in = Project(pts, plane);
  BeamsAcross across = BeamsThrough(beams, plane, in);
  std::vector<Eigen::Vector2d> through = across.through;
  const auto empty = EmptiestPlace(in.q);
  // The beams through show where the hole is (all lie in it); without them, the empty place.
  const bool shown = static_cast<int>(through.size()) >= kMinThroughBeams;
  if (!shown && (!empty || empty->second < kMinEmptyFraction * r)) {
    d.Refuse(ReasonCode::kNoTarget, "no hole in the board's points (the widest empty place is " +
                                        Centimetres(empty ? 2 * empty->second : 0.0) + " across)");
    return d;
  }
  const std::vector<Eigen::Vector3d> plane_points = PlanePointsForFit(d.board_points);
  CircleFitOptions fit;
  fit.radius = r;
  fit.plane_sigma = AlongBeamPlaneSigma(plane_points, plane);
  fit.robust_scale = o.robust_scale;
  // Where the points put the hole, before border points are taken about it: the empty place or
  // the beams' mean may lie several cm off (an unswept part of the board beside the hole, beams
  // through one side of it).
  Eigen::Vector2d c = PosteriorOfCentre(in.q, through, shown ? Mean(through) : empty->first, r,
                                        kWideHalfWidth, kWideStep)
                          .mean;
  CircleFitResult result;
  DenseBorder border;
  for (int round = 0; round < kBorderRounds; ++round) {
    if (round > 0) through = BeamsThrough(beams, plane, in).through;
    border = BorderAround(in, through, c, r);
    if (border.points.size() < 3) break;
    fit.border_sigma = std::max(kMinFitSigma, border.sigma);
    fit.uncertainty = round == kBorderRounds - 1;  // the last fit's is the pose's
    const Eigen::Vector3d start = in.origin + c.x() * in.u + c.y() * in.v;
    result = FitKnownRadiusCircle(border.points, plane_points, start, plane.normal, fit);
    if (!result.usable && !fit.uncertainty) {  // the last fit after all: check its radius
      fit.uncertainty = true;
      result = FitKnownRadiusCircle(border.points, plane_points, start, plane.normal, fit);
    }
    if (!result.usable) break;
    plane.normal = result.normal;
    plane.offset = -result.normal.dot(result.centre);
    in = Project(pts, plane);
    c = Eigen::Vector2d((result.centre - in.origin).dot(in.u),
                        (result.centre - in.origin).dot(in.v));
  }
  // The centre from the points and the beams themselves (the border points gave the plane and
  // the radius check).
  across = BeamsThrough(beams, plane, in);
  through = across.through;
  const CentrePosterior wide = PosteriorOfCentre(in.q, through, c, r, kWideHalfWidth, kWideStep);
  const double wide_sigma = std::sqrt(wide.covariance.eigenvalues().real().maxCoeff());
  const CentrePosterior post =
      PosteriorOfCentre(in.q, through, wide.mean, r, kPosteriorHalfWidth, kPosteriorStep);
  Eigen::Matrix<double, 3, 2> uv;
  uv << in.u, in.v;
  const Eigen::Vector3d centre = in.origin + uv * post.mean;
  const Eigen::Vector3d n = result.normal;
  const double along_normal = n.dot(result.centre_covariance * n);
  d.border = border.points;
  for (size_t i = 0; i < d.border.size() && i < result.residuals.size(); ++i) {
    d.border[i].residual = result.residuals[i];
    d.border[i].weight = result.weights[i];
  }
  d.board_plane = plane;
  d.centre = centre;
  d.normal = result.normal;
  d.centre_covariance = uv * post.covariance * uv.transpose() + along_normal * n * n.transpose();
  d.normal_covariance = result.normal_covariance;
  d.border_rms = result.border_rms;
  d.free_radius = result.free_radius;
  const double sigma = std::sqrt(post.covariance.eigenvalues().real().maxCoeff());
  // An empty place that is no hole (a part of the board the pattern has not yet swept) has
  // board points just beyond its edge on some sides only; a hole has them all round.
  std::vector<bool> seen(kSides, false);
  for (const Eigen::Vector2d& p : in.q) {
    const Eigen::Vector2d e = p - post.mean;
    const double rho = e.norm();
    if (rho < r || rho > r + kSideBand) continue;
    const int k = static_cast<int>((std::atan2(e.y(), e.x()) + M_PI) / (2 * M_PI) * kSides);
    seen[static_cast<size_t>(std::min(k, kSides - 1))] = true;
  }
  const int sides = static_cast<int>(std::count(seen.begin(), seen.end(), true));
  const auto in_disc = [&](const std::vector<Eigen::Vector2d>& q) {
    return std::count_if(q.begin(), q.end(),
                         [&](const auto& p) { return (p - post.mean).norm() < r; });
  };
  const auto through_disc = in_disc(through), stopped_disc = in_disc(across.stopped);
  // Where the border is the density model's (no pairs bracket the edge), its free radius is
  // biased outward between far-apart tracks: the radius check then takes the known radius's
  // distance to the bounds the beams through and the board points set.
  CircleFitResult checked = result;
  if (!border.bracketed && through_disc >= kMinThroughBeams)
    if (const auto bounds = RadiusBounds(in.q, through, post.mean)) {
      const auto [lo, hi] = *bounds;
      checked.free_radius = lo <= hi ? std::clamp(r, lo, hi) : 0.5 * (lo + hi);
      checked.free_radius_sigma = 0;
      d.free_radius = checked.free_radius;
    }
  if (stopped_disc >= kMinThroughBeams && stopped_disc > through_disc) {
    d.Refuse(ReasonCode::kOccluded,
             "the empty place in a plane's points is the shadow of something nearer (" +
                 std::to_string(stopped_disc) + " beams stopped in front of it), not the hole");
  } else if (sides < kSides - 1 && through_disc < kMinThroughBeams) {
    d.Refuse(ReasonCode::kNoTarget,
             "an empty place in the board's points, but board points just beyond its edge on " +
                 std::to_string(sides) + " of its " + std::to_string(kSides) +
                 " sides only: not the hole, or too little integrated");
  } else if (wide.clipped || post.clipped) {
    d.Refuse(ReasonCode::kTooUncertain,
             "the empty place in the board's points is wider than the hole, so its centre is "
             "not pinned down: integrate longer");
  } else if (border.points.size() < 3 || std::max(sigma, wide_sigma) > kMaxCentreSigma) {
    d.Refuse(ReasonCode::kTooUncertain, "the hole's centre is known to " +
                                            Centimetres(std::max(sigma, wide_sigma)) + " only (" +
                                            EdgeSeen(border) + "): integrate longer");
  } else if (const Verdict circle = CircleVerdict(
                 checked, target, o, std::max(o.max_border_rms, kScatterSigmas * border.sigma));
             !circle.usable) {
    d.RefuseAs(circle);
  } else {
    d.Accept();
  }
  return d;
}

}  // namespace

LidarDetection DetectDenseHole(const std::vector<Beam>& beams, const TargetSpec& target,
                               const LidarDetectionOptions& o) {
  LidarDetection d;
  const double half_diagonal = BoardHalfDiagonal(target);
  std::vector<std::string> rejected;
  const auto boards = BoardParts(beams, half_diagonal, o.board, &rejected);
  d.notes.push_back(
      "no scan layers: the hole is looked for as the empty disc in board-sized planes");
  d.notes.insert(d.notes.end(), rejected.begin(), rejected.end());
  std::optional<LidarDetection> best;
  std::vector<Eigen::Vector3d> usable;
  for (const auto& board : boards) {
    LidarDetection c = FitBoard(board, beams, target, o);
    if (c.usable) usable.push_back(c.centre);
    // The usable one, else the one that came nearest (a hole found, then refused) so that its
    // reason is the pose's, else the closest fit.
    const auto rank = [](const LidarDetection& x) { return 2 * x.usable + !x.border.empty(); };
    if (!best || rank(c) > rank(*best) ||
        (rank(c) == rank(*best) && c.border_rms < best->border_rms)) {
      if (best && !best->verdict.empty()) d.notes.push_back("a board: " + best->verdict);
      best = std::move(c);
    } else {
      d.notes.push_back("a board: " + c.verdict);
    }
  }
  if (!best) {
    d.Refuse(ReasonCode::kNoTarget,
             "no board with a hole found" +
                 (rejected.empty() ? std::string() : ": " + rejected.front()));
    return d;
  }
  best->notes.insert(best->notes.begin(), d.notes.begin(), d.notes.end());
  RefuseASecondHole(usable, target, &*best);
  return *best;
}

}  // namespace ringcal::lidar
