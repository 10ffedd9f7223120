// A virtual pinhole camera turned toward a ring seen through a fisheye lens. A circle's image is
// an ellipse only under a pinhole's projection, so the ring's region of the fisheye image is
// resampled into such a view, where the conic machinery (ellipse fits, eqs. 10-11, the circle
// refinement) stays exact for rings anywhere in the fisheye's field.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "camera/ellipse.h"
#include "camera/intrinsics.h"
#include "camera/ring_segmentation.h"

namespace ringcal {

struct PinholeView {
  Eigen::Matrix3d R_view_camera = Eigen::Matrix3d::Identity();  // p_view = R p_camera
  Intrinsics pinhole;  // the view's own camera: no distortion, its image size
};

// The view whose axis is the ray of image pixel `centre_px`, with the lens's own scale there
// (the geometric mean of its radial and tangential scales, so that pixel thresholds keep their
// meaning), large enough for a ring of `radius_px` image pixels around it and the edge search.
PinholeView ViewToward(const Intrinsics& lens, const Eigen::Vector2d& centre_px, double radius_px);

// The view's image, resampled from `gray` through the lens (bilinear; outside it, its border).
cv::Mat ResampleView(const cv::Mat& gray, const Intrinsics& lens, const PinholeView& view);

// Pixels of the view taken into the camera's image through the lens, and back (image pixels
// without a ray in front of the view are left out); the camera-frame rays of the view's pixels.
std::vector<Eigen::Vector2d> ViewToImage(const Intrinsics& lens, const PinholeView& view,
                                         const std::vector<Eigen::Vector2d>& view_px);
std::vector<Eigen::Vector2d> ImageToView(const Intrinsics& lens, const PinholeView& view,
                                         const std::vector<Eigen::Vector2d>& image_px);
Eigen::Vector3d ViewRay(const PinholeView& view, const Eigen::Vector2d& view_px);

// An ellipse of the view taken into the image as the guide of an edge search there (the edges
// are measured in the image itself, whose pixels' noise is independent; the resampled view's is
// not), its normals and curvatures those of the curve in the image.
EdgeGuide GuideInImage(const Intrinsics& lens, const PinholeView& view, const Ellipse& ellipse,
                       int samples);

}  // namespace ringcal
