#include "camera/ring_segmentation.h"

#include "common/option_check.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "camera/ellipse_fit.h"
#include "camera/ring_absence.h"

namespace ringcal {

bool RingSegmentationOptions::Check(std::string* why) const {
  // An edge fit has 5 parameters and its coverage is a share of the normals: far more than 5.
  constexpr int kMinEdgeSamples = 16;
  if (roi && (roi->width <= 0 || roi->height <= 0))
    return OptionAbove(why, "roi width and height", std::min(roi->width, roi->height), 0);
  return OptionAbove(why, "min_outer_axis_px", min_outer_axis_px, 0) &&
         OptionIn(why, "ratio_tolerance", ratio_tolerance, 0, 1) &&
         OptionIn(why, "max_centre_offset", max_centre_offset, 0, 1) &&
         OptionAtLeast(why, "edge_samples", edge_samples, kMinEdgeSamples) &&
         OptionAbove(why, "edge_search_px", edge_search_px, 0);
}

namespace {

std::vector<Eigen::Vector2d> ToPoints(const std::vector<cv::Point>& contour,
                                      const cv::Point& offset) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(contour.size());
  for (const cv::Point& p : contour) out.emplace_back(p.x + offset.x, p.y + offset.y);
  return out;
}

double Bilinear(const cv::Mat& img, double x, double y) {
  x = std::clamp(x, 0.0, img.cols - 1.001);
  y = std::clamp(y, 0.0, img.rows - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
         fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// Keys' cubic convolution (a = -0.5): less ripple than bilinear between pixel centres.
double Bicubic(const cv::Mat& img, double x, double y) {
  x = std::clamp(x, 1.0, img.cols - 2.001);
  y = std::clamp(y, 1.0, img.rows - 2.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  auto w = [](double t) {
    t = std::abs(t);
    return t < 1 ? (1.5 * t - 2.5) * t * t + 1 : t < 2 ? ((-0.5 * t + 2.5) * t - 4) * t + 2 : 0.0;
  };
  double sum = 0;
  for (int j = -1; j <= 2; ++j) {
    const float* row = img.ptr<float>(y0 + j);
    const double wy = w(y - (y0 + j));
    for (int i = -1; i <= 2; ++i) sum += wy * w(x - (x0 + i)) * row[x0 + i];
  }
  return sum;
}

// The edge's position along the normal by its area: across a step from level lo to level hi at e,
// the integral of (I - lo) / (hi - lo) over [a, b] is b - e, whatever the (symmetric or not) blur.
// Integrating the profile averages the pixel noise and the interpolation's ripple that pin a
// gradient maximum to the pixel grid. nullopt when the plateaus are not clear.
struct AreaEdge {
  double s;         // along the normal, pixels
  double variance;  // of the edge's gradient profile about s, pixels^2 (the blur's width)
};

// px: the profile is taken kAreaHalfWidthPx each way of the gradient's peak in kAreaStepPx steps,
// its plateaus read over the outer kAreaPlateauPx of each end (a blur of a pixel or two fits
// inside); an edge found more than kMaxAreaShiftPx from the peak is another step's, not this one.
constexpr double kAreaHalfWidthPx = 2.0, kAreaStepPx = 0.125, kAreaPlateauPx = 0.5;
constexpr double kMaxAreaShiftPx = 1.0;
// px: the gradient along each normal is sampled in these steps over the edge search band.
constexpr double kGradientStepPx = 0.25;
// Candidate rings are ranked by their radius ratios' misfit plus this weight (per px) of their
// ellipses' contour RMS; two candidates whose centres lie within kSameRingShare of the outer
// semi-minor axis are one ring.
constexpr double kRmsScoreWeight = 0.05;
constexpr double kSameRingShare = 0.5;

std::optional<AreaEdge> EdgeByArea(const cv::Mat& image, const Eigen::Vector2d& q,
                                   const Eigen::Vector2d& normal, double peak, bool rising) {
  const double half = kAreaHalfWidthPx, step = kAreaStepPx, plateau = kAreaPlateauPx;
  const int n = static_cast<int>(std::round(2 * half / step));
  std::vector<double> v(static_cast<size_t>(n + 1));
  // The profile is averaged over a strip one pixel wide: lines at other sub-pixel phases ripple
  // differently, and their mean ripples less.
  const Eigen::Vector2d tangent(-normal.y(), normal.x());
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = q + (peak - half + i * step) * normal;
    double sum = 0;
    for (double t : {-0.5, -0.25, 0.0, 0.25, 0.5}) {
      const Eigen::Vector2d pt = p + t * tangent;
      sum += Bicubic(image, pt.x(), pt.y());
    }
    v[static_cast<size_t>(i)] = (rising ? sum : -sum) / 5;
  }
  const int m = static_cast<int>(std::round(plateau / step));
  double lo = 0, hi = 0;
  for (int i = 0; i <= m; ++i) lo += v[static_cast<size_t>(i)], hi += v[static_cast<size_t>(n - i)];
  lo /= m + 1;
  hi /= m + 1;
  // Grey levels between the two sides' plateaus below which there is no step to locate: the
  // noise of a strip's mean (a few levels on 8-bit images) would place it.
  constexpr double kMinStepContrast = 8.0;
  if (!(hi - lo > kMinStepContrast)) return std::nullopt;
  double area = 0;
  for (int i = 0; i < n; ++i)
    area += 0.5 * step * (v[static_cast<size_t>(i)] + v[static_cast<size_t>(i + 1)] - 2 * lo);
  const double e = peak + half - area / (hi - lo);
  if (std::abs(e - peak) > kMaxAreaShiftPx) return std::nullopt;
  double second = 0;
  for (int i = 0; i < n; ++i) {
    const double d = peak - half + (i + 0.5) * step - e;
    second += (v[static_cast<size_t>(i + 1)] - v[static_cast<size_t>(i)]) * d * d;
  }
  return AreaEdge{e, second / (hi - lo)};
}

// Curvature of the ellipse at parameter phi, 1/pixels.
double Curvature(const Ellipse& e, double phi) {
  const double sa = e.a * std::sin(phi), cb = e.b * std::cos(phi);
  return e.a * e.b / std::pow(sa * sa + cb * cb, 1.5);
}

}  // namespace

EdgeGuide GuideOfEllipse(const Ellipse& e, int samples) {
  EdgeGuide g;
  for (int k = 0; k < samples; ++k) {
    const double phi = 2 * M_PI * k / samples;
    const Eigen::Vector2d q = e.PointAt(phi);
    const Eigen::Vector2d t = e.PointAt(phi + 1e-4) - e.PointAt(phi - 1e-4);
    Eigen::Vector2d normal(t.y(), -t.x());
    normal.normalize();
    if (normal.dot(q - e.centre) < 0) normal = -normal;  // outward
    g.points.push_back(q);
    g.normals.push_back(normal);
    g.curvatures.push_back(Curvature(e, phi));
  }
  return g;
}

std::vector<Eigen::Vector2d> FindEdgePoints(const cv::Mat& image, const EdgeGuide& guide,
                                            bool rising, const RingSegmentationOptions& o) {
  std::vector<Eigen::Vector2d> out;
  struct Shift {
    Eigen::Vector2d normal;
    double curvature;
  };
  std::vector<Shift> shifts;
  std::vector<double> variances;
  const double step = kGradientStepPx;
  const int n = static_cast<int>(std::round(2 * o.edge_search_px / step));
  std::vector<double> grad(static_cast<size_t>(n + 1));
  for (size_t k = 0; k < guide.points.size(); ++k) {
    const Eigen::Vector2d& q = guide.points[k];
    const Eigen::Vector2d& normal = guide.normals[k];
    double best = 0;
    int best_i = -1;
    for (int i = 0; i <= n; ++i) {
      const double s = -o.edge_search_px + i * step;
      const Eigen::Vector2d a = q + (s - 0.5) * normal, b = q + (s + 0.5) * normal;
      const double g = Bilinear(image, b.x(), b.y()) - Bilinear(image, a.x(), a.y());
      grad[static_cast<size_t>(i)] = rising ? g : -g;
      if (grad[static_cast<size_t>(i)] > best) best = grad[static_cast<size_t>(i)], best_i = i;
    }
    // Grey levels across one pixel's step below which the strongest gradient along the normal is
    // the image's noise, not the ring's edge (the step's own test, EdgeByArea's, uses the same
    // levels between the plateaus).
    constexpr double kMinEdgeGradient = 8.0;
    if (best_i <= 0 || best_i >= n || best < kMinEdgeGradient) continue;  // or at the search's end
    const double peak = -o.edge_search_px + best_i * step;
    if (const auto edge = EdgeByArea(image, q, normal, peak, rising)) {
      out.push_back(q + edge->s * normal);
      shifts.push_back({normal, guide.curvatures[k]});
      variances.push_back(edge->variance);
      continue;
    }
    // Parabola through the peak and its neighbours.
    const double gm = grad[static_cast<size_t>(best_i - 1)], g0 = grad[static_cast<size_t>(best_i)],
                 gp = grad[static_cast<size_t>(best_i + 1)];
    const double den = gm - 2 * g0 + gp;
    const double delta = std::abs(den) > 1e-12 ? 0.5 * (gm - gp) / den : 0.0;
    out.push_back(q + (-o.edge_search_px + (best_i + delta) * step) * normal);
    shifts.push_back({normal, 0.0});
  }
  // A blurred convex edge looks smaller than it is: its half-level sits sigma^2 kappa / 2 toward
  // the centre of curvature (kappa the curvature, sigma^2 the blur's variance as the profiles
  // themselves show it: optics, pixel area and interpolation together). Undone here.
  if (!variances.empty()) {
    std::nth_element(variances.begin(), variances.begin() + variances.size() / 2, variances.end());
    const double sigma2 = variances[variances.size() / 2];
    for (size_t i = 0; i < out.size(); ++i)
      out[i] += 0.5 * sigma2 * shifts[i].curvature * shifts[i].normal;
  }
  return out;
}

void DarkRegions(const cv::Mat& gray, int level, std::vector<std::vector<cv::Point>>* contours,
                 std::vector<cv::Vec4i>* hierarchy) {
  const cv::Mat mask = gray < level;
  cv::findContours(mask, *contours, *hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
}

RingSearch FindRings(const cv::Mat& gray_in, double radius_ratio,
                     const RingSegmentationOptions& o) {
  RingSearch search;
  cv::Mat gray = gray_in;
  cv::Point offset(0, 0);
  if (o.roi) {
    const cv::Rect r = *o.roi & cv::Rect(0, 0, gray_in.cols, gray_in.rows);
    if (r.area() == 0) {
      search.none.Refuse(ReasonCode::kRegionEmpty,
                         "the region of interest (" + std::to_string(o.roi->x) + ", " +
                             std::to_string(o.roi->y) + ", " + std::to_string(o.roi->width) +
                             " x " + std::to_string(o.roi->height) + ") lies outside the " +
                             std::to_string(gray_in.cols) + " x " + std::to_string(gray_in.rows) +
                             " image");
      return search;
    }
    gray = gray_in(r);
    offset = r.tl();
  }
  struct Candidate {
    Ellipse outer, inner;
    double score;
  };
  std::vector<Candidate> found;
  for (int level : kRingSearchLevels) {
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    DarkRegions(gray, level, &contours, &hierarchy);
    for (size_t i = 0; i < contours.size(); ++i) {
      if (hierarchy[i][3] >= 0 || hierarchy[i][2] < 0) continue;  // outer contours with a hole
      if (contours[i].size() < kMinRingContourPoints) continue;
      auto outer = FitEllipseAlgebraic(ToPoints(contours[i], offset));
      if (!outer || outer->b < o.min_outer_axis_px || outer->rms > kMaxContourEllipseRmsPx)
        continue;
      // The largest hole of the region is the ring's inside.
      int best_child = -1;
      double best_area = 0;
      for (int c = hierarchy[i][2]; c >= 0; c = hierarchy[static_cast<size_t>(c)][0]) {
        const double area = std::abs(cv::contourArea(contours[static_cast<size_t>(c)]));
        if (area > best_area) best_area = area, best_child = c;
      }
      if (best_child < 0 ||
          contours[static_cast<size_t>(best_child)].size() < kMinHoleContourPoints)
        continue;
      auto inner = FitEllipseAlgebraic(ToPoints(contours[static_cast<size_t>(best_child)], offset));
      if (!inner || inner->rms > kMaxContourEllipseRmsPx) continue;
      const double ra = inner->a / outer->a, rb = inner->b / outer->b;
      if (std::abs(ra - radius_ratio) > o.ratio_tolerance ||
          std::abs(rb - radius_ratio) > o.ratio_tolerance)
        continue;
      if ((inner->centre - outer->centre).norm() > o.max_centre_offset * outer->b) continue;
      const double score = std::abs(ra - radius_ratio) + std::abs(rb - radius_ratio) +
                           kRmsScoreWeight * (outer->rms + inner->rms);
      bool merged = false;
      for (Candidate& c : found) {
        if ((c.outer.centre - outer->centre).norm() < kSameRingShare * outer->b) {
          if (score < c.score) c = {*outer, *inner, score};
          merged = true;
        }
      }
      if (!merged) found.push_back({*outer, *inner, score});
    }
  }
  if (found.empty()) {
    search.none = WhyNoRing(gray, radius_ratio, o);
    return search;
  }
  std::sort(found.begin(), found.end(),
            [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  // No smoothing beyond the optics' own: a blur moves the gradient maximum of a curved edge
  // toward the centre of curvature (by about sigma^2 / 2R), which shows as a depth bias (0.8 px
  // of extra blur doubled the median depth error, 0.027 % to 0.048 %).
  cv::Mat grey;
  gray_in.convertTo(grey, CV_32F);
  for (const Candidate& c : found) {
    RingEdges edges;
    edges.outer_guess = c.outer;
    edges.inner_guess = c.inner;
    edges.outer = FindEdgePoints(grey, GuideOfEllipse(c.outer, o.edge_samples), true, o);
    edges.inner = FindEdgePoints(grey, GuideOfEllipse(c.inner, o.edge_samples), false, o);
    edges.outer_samples = edges.inner_samples = o.edge_samples;
    search.rings.push_back(std::move(edges));
  }
  return search;
}

}  // namespace ringcal
