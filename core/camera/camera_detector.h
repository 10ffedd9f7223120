// The camera side of a pose (paper III-B) with given intrinsics: the ring in the image, its two
// ellipses and the circle's pose in the camera frame, with a verdict in words.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "camera/circle_pose.h"
#include "camera/ellipse.h"
#include "camera/ellipse_fit.h"
#include "camera/intrinsics.h"
#include "camera/pinhole_view.h"
#include "camera/ring_segmentation.h"
#include "common/verdict.h"
#include "domain/dataset.h"

namespace ringcal {

// px: the range of CameraDetectionOptions::max_edge_rms_px. Below a tenth of a pixel no real
// edge fits its ellipse; beyond 50 px the points are no ellipse's.
constexpr double kMinEdgeRmsPx = 0.1;
constexpr double kMaxEdgeRmsPx = 50;

struct CameraDetectionOptions {
  RingSegmentationOptions segmentation;
  double min_edge_coverage = 0.7;  // fraction of each boundary's normals with an edge on the fit
  double max_edge_rms_px = 1.0;    // edge points about the fitted ellipse
  // The inner edge, measured on the plane the outer edge gives, may differ from the manifest's
  // inner radius by this fraction (or by 5 of its standard errors on noisy edges) before the pose
  // is refused: beyond it the manifest's radii are not the board's. 0: no check. Simulated poses
  // measure within 0.13 % (1.3 % with 10 grey levels of noise and 1.5 px of blur).
  double max_inner_radius_misfit = 0.02;
  bool Check(std::string* why) const;
};

// usable: the pose in the camera frame is known; verdict: "ok", or why the pose cannot be used.
struct CameraDetection : Verdict {
  bool ring_measured = false;  // one ring found and its two ellipses fitted
  // Refused as more than one ring is in view: a region of interest around one would choose it
  // (the verdict names the manifest's image_roi; the workbench says how to draw one).
  bool needs_region = false;
  // Fitted ellipses in ideal pixels: the pinhole's undistorted ones, or with a fisheye lens those
  // of `view`, a pinhole view turned toward the ring.
  Ellipse outer, inner;
  std::optional<PinholeView> view;
  std::vector<Eigen::Vector2d> outer_edges, inner_edges;  // sub-pixel edge points, image pixels
  int outer_samples = 0, inner_samples = 0;               // normals tried for them (coverage)
  // The edge points kept for the fits (those on the ellipses), in the ellipses' ideal pixels.
  std::vector<Eigen::Vector2d> outer_ideal, inner_ideal;
  CirclePose closed_form;  // eqs. 10-11 from the outer ellipse, disambiguated by the inner one
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // camera frame, m (the rings' common centre)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // toward the camera
  Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d normal_covariance = Eigen::Matrix3d::Zero();
  double rms_px = 0;
  double inner_radius_measured = 0, inner_radius_sigma = 0;  // m, on the plane (RingPoseResult)
  int rings_found = 0;
  // With more than one ring in view: each one's outer edge (from its contour, image pixels), for
  // the user to see which to draw a region of interest around.
  std::vector<Ellipse> rings_in_view;
  int image_width = 0, image_height = 0;
};

// The ellipse fit of the ring's edge points: geometric, with a Huber loss of 1 px against stray
// points. The ring's pose is refined on the edge points themselves from the closed form of these
// ellipses, so a bias correction of the fit moves neither it nor the transform (Box's and a blend
// toward a penalised fit on partial arcs were measured on the detector's own points and gave the
// same circles and transform within 0.01 mm, so were removed: `ringcal_bench_ring_fits` of
// commit 07a1d61).
EllipseFitOptions RingEllipseFitOptions();

// The ring in the image and its ellipses, without the pose. With `intrinsics` the edge points are
// undistorted first (through a fisheye: found again in a pinhole view turned toward the ring);
// without them (intrinsics still to be estimated from the target) the camera is taken to have no
// lens distortion. Sets ring_measured, or the verdict saying why not.
CameraDetection MeasureCameraRing(const cv::Mat& gray, const Intrinsics* intrinsics,
                                  const TargetSpec& target,
                                  const CameraDetectionOptions& options = {});

// The circle's pose from a measured ring and the intrinsics it was measured with (or estimated
// from it): sets usable, the pose and its covariance, or the verdict.
void EstimateCameraPose(const Intrinsics& intrinsics, const TargetSpec& target,
                        CameraDetection* detection, const CameraDetectionOptions& options = {});

// The ellipses fitted again from the edge points through another pinhole distortion (the joint
// refinement's k1, k2, or none again): sets ring_measured or the verdict, as MeasureCameraRing
// does; the pose is then to be estimated again. A ring found through a fisheye's view is left as
// it is (its edges were measured along that view).
void RefitCameraRing(const Intrinsics& intrinsics, CameraDetection* detection,
                     const CameraDetectionOptions& options = {});

// Both steps.
CameraDetection DetectCameraTarget(const cv::Mat& gray, const Intrinsics& intrinsics,
                                   const TargetSpec& target,
                                   const CameraDetectionOptions& options = {});

}  // namespace ringcal
