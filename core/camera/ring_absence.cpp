#include "camera/ring_absence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "camera/ellipse_fit.h"

namespace ringcal {

namespace {

// How far a contour point may be from an ellipse and lie on it, pixels: the contour's pixel
// steps and a printed edge's blur.
constexpr double kOnEdgePx = 2.0;
// And how far from the other edge, taken as the first scaled by the radius ratio about its
// centre, as a share of its semi-major axis: under perspective the inner edge's ellipse is not
// quite the outer one's scaled (its centre moves by up to a few percent of the axis).
constexpr double kScaledEdgeShare = 0.03;
// Share of each edge's circumference a region must follow to be a piece of a ring: a third (a
// ring with less of its edges in view is no longer told from any curved dark shape).
constexpr double kMinEdgeShare = 0.3;

double Circumference(const Ellipse& e) {  // Ramanujan's approximation
  const double h = std::pow(e.a - e.b, 2) / std::pow(e.a + e.b, 2);
  return M_PI * (e.a + e.b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

std::vector<Eigen::Vector2d> ToPoints(const std::vector<cv::Point>& contour) {
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point& p : contour) out.emplace_back(p.x, p.y);
  return out;
}

std::optional<Ellipse> HullEllipse(const std::vector<cv::Point>& contour) {
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  if (hull.size() < 6) return std::nullopt;
  return FitEllipseAlgebraic(ToPoints(hull));
}

// Whether `points` (a region's boundaries) follow both edges of a ring whose outer edge is
// `outer`: at least kMinEdgeShare of each.
bool FollowsBothEdges(const std::vector<Eigen::Vector2d>& points, const Ellipse& outer,
                      double ratio) {
  Ellipse inner = outer;
  inner.a *= ratio;
  inner.b *= ratio;
  const double inner_tolerance = kOnEdgePx + kScaledEdgeShare * inner.a;
  double on_outer = 0, on_inner = 0;
  for (const Eigen::Vector2d& p : points) {
    if (outer.Distance(p) < kOnEdgePx)
      ++on_outer;
    else if (inner.Distance(p) < inner_tolerance)
      ++on_inner;
  }
  // A contour's points are a pixel or a diagonal apart: their count is about its length.
  return on_outer >= kMinEdgeShare * Circumference(outer) &&
         on_inner >= kMinEdgeShare * Circumference(inner);
}

// How a region (`index` of `contours`) sits on the ring whose outer edge is `outer`, as shares
// of pixels: how much of the band between the ring's edges it covers (the band narrowed by a
// pixel on each side), how much of it lies on the band (widened by kOnEdgePx), and how much of a
// rim just outside the outer edge it leaves free (a ring's outer edge is an edge: a board, not
// more dark, lies beyond it).
struct BandCover {
  double band_covered = 0, region_on_band = 0, rim_free = 0;
};
BandCover CoverOfBand(const std::vector<std::vector<cv::Point>>& contours,
                      const std::vector<cv::Vec4i>& hierarchy, size_t index, const Ellipse& outer,
                      double ratio, const cv::Size& image) {
  // Pixels beyond kOnEdgePx read as the rim around the ring: 15 % of its outer semi-axis, and 3
  // px at least on a small ring.
  constexpr double kRimShare = 0.15, kMinRimPx = 3.0;
  const double rim = std::max(kMinRimPx, kRimShare * outer.a);
  const int half = static_cast<int>(outer.a + kOnEdgePx + rim + 2);
  const cv::Rect box = (cv::boundingRect(contours[index]) |
                        cv::Rect(static_cast<int>(outer.centre.x()) - half,
                                 static_cast<int>(outer.centre.y()) - half, 2 * half, 2 * half)) &
                       cv::Rect(cv::Point(0, 0), image);
  cv::Mat region = cv::Mat::zeros(box.size(), CV_8U);
  cv::drawContours(region, contours, static_cast<int>(index), 255, cv::FILLED, cv::LINE_8,
                   hierarchy, 1, -box.tl());
  const cv::Point2f c(static_cast<float>(outer.centre.x() - box.x),
                      static_cast<float>(outer.centre.y() - box.y));
  const float angle = static_cast<float>(outer.angle * 180 / M_PI);
  // The pixels between the ellipses `outer` grown by `from` and by `to` (pixels, negative inward;
  // `from` below -outer.b * (1 - ratio) reaching into the inner edge scaled by the ratio).
  auto annulus = [&](double inner_a, double inner_b, double outer_a, double outer_b) {
    cv::Mat m = cv::Mat::zeros(box.size(), CV_8U);
    auto disc = [&](double a, double b, int value) {
      if (a <= 0 || b <= 0) return;
      const cv::Size2f size(static_cast<float>(2 * a), static_cast<float>(2 * b));
      cv::ellipse(m, cv::RotatedRect(c, size, angle), value, cv::FILLED);
    };
    disc(outer_a, outer_b, 255);
    disc(inner_a, inner_b, 0);
    return m;
  };
  const cv::Mat narrow =
      annulus(ratio * outer.a + 1, ratio * outer.b + 1, outer.a - 1, outer.b - 1);
  const cv::Mat wide = annulus(ratio * outer.a - kOnEdgePx, ratio * outer.b - kOnEdgePx,
                               outer.a + kOnEdgePx, outer.b + kOnEdgePx);
  const cv::Mat beyond = annulus(outer.a + kOnEdgePx, outer.b + kOnEdgePx,
                                 outer.a + kOnEdgePx + rim, outer.b + kOnEdgePx + rim);
  BandCover cover;
  const double in_band = cv::countNonZero(narrow), in_region = cv::countNonZero(region),
               in_rim = cv::countNonZero(beyond);
  if (in_band > 0) cover.band_covered = cv::countNonZero(narrow & region) / in_band;
  if (in_region > 0) cover.region_on_band = cv::countNonZero(wide & region) / in_region;
  if (in_rim > 0) cover.rim_free = 1 - cv::countNonZero(beyond & region) / in_rim;
  return cover;
}

// A region that is a piece of a ring lies on the ring's band, nearly all of it, and covers near
// half of it or more (a ring more than half hidden is no longer told from any dark curve); one
// merged with something dark in front of the ring covers nearly all the band (the dark in front
// keeps it dark), whatever else it holds, and leaves half the rim beyond the outer edge free.
// Shares of pixels.
constexpr double kPieceOnBand = 0.9;
constexpr double kPieceCoversBand = 0.45;
constexpr double kMergedCoversBand = 0.9;
constexpr double kMergedRimFree = 0.5;
// Smallest hole of a ring of another ratio, as a share of its outer edge: a dark blob with a
// speck of light in it is not told a ring.
constexpr double kMinOtherRatio = 0.3;
// Smallest ring told partly hidden or cut, semi-minor axis in pixels: a smaller curved piece of
// dark (a letter, a cable's loop, a shadow) matches a piece of a ring's band too often; such a
// ring gets the plain "no ring found".
constexpr double kMinPieceAxisPx = 20;

}  // namespace

Verdict WhyNoRing(const cv::Mat& gray, double radius_ratio, const RingSegmentationOptions& o) {
  Verdict none;
  const std::string where = o.roi ? " inside the region of interest" : "";
  bool hidden = false, cut = false;
  double other_ratio = 0;
  for (int level : kRingSearchLevels) {
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    DarkRegions(gray, level, &contours, &hierarchy);
    for (size_t i = 0; i < contours.size(); ++i) {
      if (hierarchy[i][3] >= 0 || contours[i].size() < kMinRingContourPoints)
        continue;  // outer boundaries
      const cv::Rect box = cv::boundingRect(contours[i]);
      if (std::min(box.width, box.height) < 2 * o.min_outer_axis_px) continue;
      // The region's boundaries, and its largest hole.
      std::vector<Eigen::Vector2d> points = ToPoints(contours[i]);
      int hole = -1;
      double hole_area = 0;
      for (int c = hierarchy[i][2]; c >= 0; c = hierarchy[static_cast<size_t>(c)][0]) {
        const auto& h = contours[static_cast<size_t>(c)];
        const double area = std::abs(cv::contourArea(h));
        if (area > hole_area) hole_area = area, hole = c;
      }
      if (hole >= 0)
        for (const cv::Point& p : contours[static_cast<size_t>(hole)])
          points.emplace_back(p.x, p.y);
      // The outer edge from the region's hull (a ring cut short keeps its outer arc there), or
      // from its hole's (a ring merged with something dark in front of it keeps its hole).
      std::vector<std::pair<Ellipse, bool>> outers;  // and whether from the hole
      if (auto e = HullEllipse(contours[i])) outers.emplace_back(*e, false);
      std::optional<Ellipse> inner;
      if (hole >= 0 && contours[static_cast<size_t>(hole)].size() >= kMinHoleContourPoints)
        inner = HullEllipse(contours[static_cast<size_t>(hole)]);
      if (inner) {
        Ellipse e = *inner;
        e.a /= radius_ratio;
        e.b /= radius_ratio;
        outers.emplace_back(e, true);
      }
      for (const auto& [e, from_hole] : outers) {
        if (e.b < std::max(kMinPieceAxisPx, o.min_outer_axis_px) ||
            !FollowsBothEdges(points, e, radius_ratio))
          continue;
        const BandCover cover = CoverOfBand(contours, hierarchy, i, e, radius_ratio, gray.size());
        const bool piece =
            cover.region_on_band >= kPieceOnBand && cover.band_covered >= kPieceCoversBand;
        const bool merged = from_hole && cover.band_covered >= kMergedCoversBand &&
                            cover.rim_free >= kMergedRimFree;
        if (!piece && !merged) continue;
        const bool at_border =
            box.x == 0 || box.y == 0 || box.br().x == gray.cols || box.br().y == gray.rows;
        (at_border ? cut : hidden) = true;
      }
      // Whole, elliptic edges in another ratio.
      const auto whole = FitEllipseAlgebraic(ToPoints(contours[i]));
      const auto hole_fit = hole >= 0
                                ? FitEllipseAlgebraic(ToPoints(contours[static_cast<size_t>(hole)]))
                                : std::nullopt;
      if (whole && hole_fit && whole->rms <= kMaxContourEllipseRmsPx &&
          hole_fit->rms <= kMaxContourEllipseRmsPx && whole->b >= o.min_outer_axis_px) {
        const double ra = hole_fit->a / whole->a, rb = hole_fit->b / whole->b;
        if (std::abs(ra - rb) < o.ratio_tolerance && 0.5 * (ra + rb) >= kMinOtherRatio &&
            whole->b >= kMinPieceAxisPx)
          other_ratio = 0.5 * (ra + rb);
      }
    }
  }
  if (cut) {
    none.Refuse(ReasonCode::kCutByBorder, "the ring looks cut by the image's border" + where +
                                              ": a piece of a ring runs off the image");
    return none;
  }
  if (hidden) {
    none.Refuse(ReasonCode::kOccluded,
                "the ring looks partly hidden" + where +
                    ": pieces of both its edges are there, not the whole of them (something in "
                    "front of the ring?)");
    return none;
  }
  char text[200];
  if (other_ratio > 0) {
    std::snprintf(text, sizeof text,
                  "no ring of the target's ratio%s: a ring whose hole is %.2f of its outer edge "
                  "is there, not %.2f (another target, or wrong radii in the manifest?)",
                  where.c_str(), other_ratio, radius_ratio);
    none.Refuse(ReasonCode::kSizeMisfit, text);
    return none;
  }
  std::snprintf(text, sizeof text,
                "no ring found: no dark region with a concentric hole in the ratio %.2f of the "
                "ring's radii%s",
                radius_ratio, where.c_str());
  none.Refuse(o.roi ? ReasonCode::kRegionEmpty : ReasonCode::kNoTarget, text);
  return none;
}

}  // namespace ringcal
