// Finding the black ring in an image: dark regions (at several grey levels, since what shows
// through the hole can be anything but the printed black) whose outer and inner boundaries are
// nested, concentric ellipses in the ratio of the ring's radii. Then sub-pixel edge points along
// both boundaries along the normals of the first ellipses: each step's position by its area
// around the gradient maximum, the blur's curvature shrink undone.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "camera/ellipse.h"
#include "common/verdict.h"

namespace ringcal {

// The grey levels the image is thresholded at, darker first: what shows through the hole can be
// anything but the printed black, so one of them separates the ring from both its sides.
inline constexpr int kRingSearchLevels[] = {40, 55, 70, 85, 100, 120, 140, 165};

// A region's boundary is taken for an ellipse when the algebraic fit lies within this of its
// contour, RMS (px): a contour's pixel steps leave some 0.3-0.5 px; a corner or a notch several.
inline constexpr double kMaxContourEllipseRmsPx = 1.5;

// Contour points a region's outer boundary, and the hole in it, need to be taken for a ring's
// edges: fewer are a speck or a letter's loop, too small for an ellipse to mean a ring.
inline constexpr size_t kMinRingContourPoints = 20;
inline constexpr size_t kMinHoleContourPoints = 12;

// The dark regions of `gray` at one of those levels: their boundaries, and how they nest
// (cv::RETR_CCOMP: outer boundaries, each with its holes).
void DarkRegions(const cv::Mat& gray, int level, std::vector<std::vector<cv::Point>>* contours,
                 std::vector<cv::Vec4i>* hierarchy);

struct RingSegmentationOptions {
  double min_outer_axis_px = 8;    // smallest ring taken (semi-axis), pixels
  double ratio_tolerance = 0.12;   // |inner/outer axis ratio - radius ratio|
  double max_centre_offset = 0.2;  // concentricity, as a fraction of the outer semi-minor axis
  std::optional<cv::Rect> roi;     // only this part of the image
  int edge_samples = 480;          // normals per boundary for the sub-pixel edges
  double edge_search_px = 4;       // how far along a normal the edge is looked for
  bool Check(std::string* why) const;
};

struct RingEdges {
  Ellipse outer_guess, inner_guess;           // from the region's contours
  std::vector<Eigen::Vector2d> outer, inner;  // sub-pixel edge points, pixels
  int outer_samples = 0, inner_samples = 0;   // normals tried (for coverage)
};

struct RingSearch {
  std::vector<RingEdges> rings;  // every ring found, best first
  Verdict none;                  // when none: why (never usable)
};

// A closed curve near an edge, sampled: where to look for the edge (image pixels), outward unit
// normals along which to look, and the curve's curvature there (1/pixels, for the blur's shrink).
struct EdgeGuide {
  std::vector<Eigen::Vector2d> points, normals;
  std::vector<double> curvatures;
};
EdgeGuide GuideOfEllipse(const Ellipse& ellipse, int samples);

// Sub-pixel edge points along the guide's normals in `image` (CV_32F), within edge_search_px of
// it. `rising`: intensity grows outward (dark ring inside, white board outside); otherwise it
// falls outward (hole inside, ring outside).
std::vector<Eigen::Vector2d> FindEdgePoints(const cv::Mat& image, const EdgeGuide& guide,
                                            bool rising, const RingSegmentationOptions& options);

// radius_ratio: inner_radius / outer_radius of the target.
RingSearch FindRings(const cv::Mat& gray, double radius_ratio,
                     const RingSegmentationOptions& options);

}  // namespace ringcal
