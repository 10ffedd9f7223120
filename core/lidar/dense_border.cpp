#include "lidar/dense_border.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "lidar/circle_fit.h"

namespace ringcal::lidar {

namespace {

// Directions around the hole for its border points: 72 where the cloud is dense, fewer where it
// is sparse, so that each holds kPointsPerSector points of the band beyond the edge on average.
constexpr int kMaxSectors = 72;
constexpr int kMinSectors = 12;
constexpr double kPointsPerSector = 4.0;
constexpr double kDensityBand = 0.08;  // m beyond the edge, inside the ring, where density is read
// Board points nearer the centre than this share of the radius are not the edge's, however far
// off the centre guessed (stray returns in the hole); nearer ones than that are.
constexpr double kInnerBorderShare = 0.5;
// m: a beam that crosses the board's plane inside the board and returns from this much farther
// went through the hole, from this much nearer stopped in front of the board: five times the
// worst range noise (3 cm), beyond the board's thickness; a return between is the board itself or
// a mixed edge return, proof of nothing.
constexpr double kThroughMargin = 0.15;
// The hole's edge where a board point and a beam through lie on either side of it, closer than
// kMaxBracket times the pattern's spacing (the next along a track, or the one after a dropout),
// looked for within kBracketBand (m) of the edge as the centre's first estimate places it;
// used as the border once kMinBracketed such edge points are found (three tracks across, each
// bracketed at both ends: the circle's centre and radius with three to spare).
constexpr double kMaxBracket = 2.0;
constexpr double kBracketBand = 0.08;
constexpr int kMinBracketed = 6;
// Points of each kind near the edge the pairs are looked among (all pairs are tried: a long
// integration's tens of thousands would take minutes).
constexpr size_t kMaxBracketPoints = 3000;
// Returns on the wrong side of the hole's edge a radius bound leaves out: a stray return or two
// (a mixed edge return, a speck in the hole) must not set it.
constexpr size_t kStrayReturns = 2;

// The median distance from each of `q` to its nearest other (m): the pattern's spacing along its
// tracks.
double Spacing(const std::vector<Eigen::Vector2d>& q) {
  std::vector<double> nearest;
  for (size_t i = 0; i < q.size(); ++i) {
    double best = INFINITY;
    for (size_t j = 0; j < q.size(); ++j)
      if (j != i) best = std::min(best, (q[i] - q[j]).squaredNorm());
    nearest.push_back(std::sqrt(best));
  }
  if (nearest.empty()) return INFINITY;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

// The edge where the beams show it from both sides: a board point and the beam through nearest
// it, closer than kMaxBracket of the pattern's spacing (neighbours along a track, one on each side
// of the edge), each used once. The edge lies between them, taken at the middle; uniform over the
// gap, its sigma is the gap over sqrt(12). Empty where too few pairs are found.
DenseBorder BracketedBorder(const InPlane& in, const std::vector<Eigen::Vector2d>& through,
                            const Eigen::Vector2d& c, double r) {
  const auto near_edge = [&](const std::vector<Eigen::Vector2d>& q) {
    std::vector<Eigen::Vector2d> out;
    for (const Eigen::Vector2d& p : q)
      if (std::abs((p - c).norm() - r) < kBracketBand) out.push_back(p);
    // Every k-th only of a long integration: pairs are then farther apart, and their sigma says so.
    const size_t stride = out.size() / kMaxBracketPoints + 1;
    for (size_t i = 0; i * stride < out.size(); ++i) out[i] = out[i * stride];
    out.resize((out.size() + stride - 1) / stride);
    return out;
  };
  const std::vector<Eigen::Vector2d> board = near_edge(in.q), beams = near_edge(through);
  DenseBorder out;
  if (board.size() < 2 || beams.empty()) return out;
  const double limit = kMaxBracket * Spacing(board);
  // For each board point, the nearest beam through whose own nearest board point it is.
  std::vector<int> pair(board.size(), -1);
  std::vector<double> gap(board.size(), INFINITY);
  for (size_t t = 0; t < beams.size(); ++t) {
    size_t best = 0;
    for (size_t b = 1; b < board.size(); ++b)
      if ((board[b] - beams[t]).squaredNorm() < (board[best] - beams[t]).squaredNorm()) best = b;
    const double d = (board[best] - beams[t]).norm();
    if (d < limit && d < gap[best]) gap[best] = d, pair[best] = static_cast<int>(t);
  }
  double sum2 = 0;
  for (size_t b = 0; b < board.size(); ++b) {
    if (pair[b] < 0) continue;
    const Eigen::Vector2d m = 0.5 * (board[b] + beams[static_cast<size_t>(pair[b])]);
    BorderPoint p;
    p.point = in.origin + m.x() * in.u + m.y() * in.v;
    p.layer = -1;
    out.points.push_back(p);
    sum2 += gap[b] * gap[b] / 12.0;
  }
  if (static_cast<int>(out.points.size()) < kMinBracketed) return {};
  out.sigma = std::sqrt(sum2 / static_cast<double>(out.points.size()));
  out.bracketed = true;
  return out;
}

}  // namespace

InPlane Project(const std::vector<const Beam*>& pts, const PlaneFit& plane) {
  InPlane in;
  in.origin = -plane.offset * plane.normal;
  PlaneBasis(plane.normal, &in.u, &in.v);
  for (const Beam* b : pts) {
    const double den = plane.normal.dot(b->point);
    const Eigen::Vector3d p =
        std::abs(den) > 1e-9 ? Eigen::Vector3d(b->point * (-plane.offset / den)) : b->point;
    in.q.emplace_back((p - in.origin).dot(in.u), (p - in.origin).dot(in.v));
  }
  return in;
}

BeamsAcross BeamsThrough(const std::vector<Beam>& beams, const PlaneFit& plane, const InPlane& in) {
  std::vector<cv::Point2f> q, hull;
  for (const Eigen::Vector2d& p : in.q)
    q.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  BeamsAcross out;
  if (q.size() < 3) return out;
  cv::convexHull(q, hull);
  for (const Beam& b : beams) {
    const double den = plane.normal.dot(b.point);
    if (std::abs(den) < 1e-9) continue;
    const double s = -plane.offset / den;  // the plane crossing is s times the return's position
    if (s <= 0 || std::abs(1 - s) * b.range < kThroughMargin) continue;
    const Eigen::Vector3d x = s * b.point - in.origin;
    const cv::Point2f at(static_cast<float>(x.dot(in.u)), static_cast<float>(x.dot(in.v)));
    if (cv::pointPolygonTest(hull, at, false) > 0)
      (s < 1 ? out.through : out.stopped).emplace_back(at.x, at.y);
  }
  return out;
}

Eigen::Vector2d Mean(const std::vector<Eigen::Vector2d>& q) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : q) sum += p;
  return sum / static_cast<double>(q.size());
}

DenseBorder BorderAround(const InPlane& in, const std::vector<Eigen::Vector2d>& through,
                         const Eigen::Vector2d& c, double r) {
  if (DenseBorder bracketed = BracketedBorder(in, through, c, r); !bracketed.points.empty())
    return bracketed;
  int in_band = 0;
  for (const Eigen::Vector2d& p : in.q) {
    const double rho = (p - c).norm();
    if (rho >= r && rho <= r + kDensityBand) ++in_band;
  }
  const int sectors =
      std::clamp(static_cast<int>(in_band / kPointsPerSector), kMinSectors, kMaxSectors);
  const double sector = 2 * M_PI / sectors;
  std::vector<int> nearest(static_cast<size_t>(sectors), -1);
  std::vector<int> count(static_cast<size_t>(sectors), 0);
  for (size_t i = 0; i < in.q.size(); ++i) {
    const Eigen::Vector2d d = in.q[i] - c;
    const double rho = d.norm();
    if (rho < kInnerBorderShare * r || rho > r + kDensityBand) continue;
    const int k =
        std::min(sectors - 1, static_cast<int>((std::atan2(d.y(), d.x()) + M_PI) / sector));
    if (rho >= r) ++count[static_cast<size_t>(k)];
    const int n = nearest[static_cast<size_t>(k)];
    if (n < 0 || rho < (in.q[static_cast<size_t>(n)] - c).norm())
      nearest[static_cast<size_t>(k)] = static_cast<int>(i);
  }
  DenseBorder out;
  out.sectors = sectors;
  std::vector<double> gaps;
  for (int k = 0; k < sectors; ++k) {
    const int n = nearest[static_cast<size_t>(k)];
    if (n < 0) continue;
    ++out.sectors_seen;
    // Points beyond the edge at density lambda: the first one lies 1 / (lambda r dtheta) out on
    // average; lambda from the sector's count in the band beyond the edge.
    const double band_area = 0.5 * sector * (std::pow(r + kDensityBand, 2) - r * r);
    const double lambda = std::max(1, count[static_cast<size_t>(k)]) / band_area;
    const double gap = 1.0 / (lambda * r * sector);
    const Eigen::Vector2d d = in.q[static_cast<size_t>(n)] - c;
    const Eigen::Vector2d b = c + d.normalized() * std::max(0.0, d.norm() - gap);
    BorderPoint p;
    p.point = in.origin + b.x() * in.u + b.y() * in.v;
    p.layer = -1;
    out.points.push_back(p);
    gaps.push_back(gap);
  }
  // The RMS of the expected gaps: what the border points' scatter about the circle should be.
  double sum2 = 0;
  for (double g : gaps) sum2 += g * g;
  if (!gaps.empty()) out.sigma = std::sqrt(sum2 / static_cast<double>(gaps.size()));
  return out;
}

std::optional<std::pair<double, double>> RadiusBounds(const std::vector<Eigen::Vector2d>& board,
                                                      const std::vector<Eigen::Vector2d>& through,
                                                      const Eigen::Vector2d& c) {
  if (board.size() <= kStrayReturns || through.size() <= kStrayReturns) return std::nullopt;
  const auto distances = [&](const std::vector<Eigen::Vector2d>& q) {
    std::vector<double> d;
    for (const Eigen::Vector2d& p : q) d.push_back((p - c).norm());
    return d;
  };
  std::vector<double> out = distances(board), in = distances(through);
  std::nth_element(out.begin(), out.begin() + kStrayReturns, out.end());
  std::nth_element(in.begin(), in.begin() + kStrayReturns, in.end(), std::greater<double>());
  return std::make_pair(in[kStrayReturns], out[kStrayReturns]);
}

}  // namespace ringcal::lidar
