// The picture the user judges a calibration by: a pose's lidar impacts projected into its image,
// coloured by range, and the lidar's hole circle projected over the camera's detected ring.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "camera/intrinsics.h"
#include "camera/pinhole_view.h"
#include "common/status.h"
#include "domain/scan.h"
#include "geometry/rigid3.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

// The range the workbench offers for the impacts' look: fainter than a tenth the points read as
// "nothing projected"; dots of a radius beyond 8 px cover the ring's edges they are checked
// against.
constexpr double kMinOverlayOpacity = 0.1;
constexpr int kMaxOverlayPointRadiusPx = 8;

struct OverlayOptions {
  double min_range = 0, max_range = 0;  // colour scale, m; 0 = from the points
  // pixels: a dot a lidar impact, small enough that a 640-px image's ring edge stays visible
  int point_radius = 2;
  double opacity = 0.85;  // of the dots over the image: the image shows through a little
  bool legend = true;     // the range colours' key at the bottom left, in metres
};

// Points of an ellipse fitted in ideal pixels (the pinhole's undistorted ones, or those of a
// fisheye's `view`: CameraDetection::view), taken back into the image through the lens (what is
// drawn over the image).
std::vector<Eigen::Vector2d> EllipseInImage(const Ellipse& ellipse, const Intrinsics& intrinsics,
                                            const std::optional<PinholeView>& view,
                                            int count = 120);

// The lidar's hole circle of a pose, taken into the camera by T_camera_lidar and projected; none
// when part of it is behind the camera.
std::vector<Eigen::Vector2d> LidarCircleInImage(const lidar::LidarDetection& lidar,
                                                const Rigid3& T_camera_lidar,
                                                const Intrinsics& intrinsics, double hole_radius,
                                                int count = 120);

// A board's outline (its four corners in the camera frame, in turn) projected, each side cut into
// pieces so that a lens bends it as it bends the board; none when part of it is behind the camera.
std::vector<Eigen::Vector2d> OutlineInImage(const std::array<Eigen::Vector3d, 4>& corners,
                                            const Intrinsics& intrinsics, int per_side = 32);

// A chessboard pose's rectangle fitted in the scan, taken into the camera by T_camera_lidar and
// projected (OutlineInImage); none for a ring's pose, or when part of it is behind the camera.
std::vector<Eigen::Vector2d> LidarRectangleInImage(const PoseState& pose,
                                                   const Rigid3& T_camera_lidar,
                                                   const Intrinsics& intrinsics);

// `image` in colour (BGR). The scans' points go through T_camera_lidar and the intrinsics (with
// distortion); points behind the camera or out of its view (ViewAngle) are left out. With a
// detection, what the camera found is drawn in green (the ring's fitted ellipses; a chessboard's
// corners and board outline) and what the lidar found in magenta, taken into the camera by
// T_camera_lidar (the hole's circle; the board's fitted rectangle).
cv::Mat DrawOverlay(const cv::Mat& image, const std::vector<Scan>& scans,
                    const Rigid3& T_camera_lidar, const Intrinsics& intrinsics,
                    const PoseState* detection, double hole_radius,
                    const OverlayOptions& options = {});

// The regions of interest a pose was detected in, drawn over `picture` in violet: the image
// rectangle as a dashed frame, the lidar box (in the scans' frame) as its twelve edges taken into
// the camera by T_camera_lidar and projected (parts behind the camera or out of its view left out).
void DrawRegions(cv::Mat& picture, const std::optional<ImageRoi>& image_roi,
                 const std::optional<LidarBox>& lidar_box, const Rigid3& T_camera_lidar,
                 const Intrinsics& intrinsics);

// The overlay of a pose from its files: its image in colour and its scans read again (a scan
// that cannot be read is left out), drawn by DrawOverlay, with the pose's regions of interest
// (DrawRegions). An error when the image cannot be read.
StatusOr<cv::Mat> PoseOverlay(const Dataset& dataset, const PoseEntry& entry,
                              const PoseState* detection, const Rigid3& T_camera_lidar,
                              const Intrinsics& intrinsics, const OverlayOptions& options = {});

}  // namespace ringcal::pipeline
