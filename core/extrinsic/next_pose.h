// Which pose to add next: from the used poses' geometry and their detections' covariances, the
// translation axis of the transform worst determined and the board placement that would shrink it
// most.
//
// Model (first order, the solver's own residuals): a pose adds the information of its circle's
// centre (3) and normal (2, across it) about the transform's right perturbation. A candidate's
// detection covariances are the used poses' scaled to its distance: the camera centre's across
// its ray with the distance, along it with its square (a circle's depth comes from its apparent
// size), the lidar's and both normals' with the distance; the mean over the used poses of those
// normalised covariances stands for every candidate (the board's tilt is assumed not to change
// them). The part of the covariance no pose can shrink (the intrinsics', a depth scale shared by
// every pose) is what the reported covariance holds beyond the poses' own information, and stays.
// Candidates: distances and heights of the used poses' span (widened by a fifth of it), bearings
// where the whole circle stays inside the image, the board facing the lidar or turned about its
// vertical or horizontal axis.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "camera/intrinsics.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

struct PosePair;

struct NextPoseHint {
  // The translation axis of the covariance (0 camera x, right; 1 camera y, down; 2 camera z,
  // forward) with the largest 1-sigma, that 1-sigma now and as predicted with the suggested pose.
  int axis = 0;
  double sigma_now = 0, sigma_after = 0;  // m
  // The suggested board: its centre in the lidar frame, and what that is as a placement: range
  // from the lidar, bearing (rad, left of the lidar's x axis positive), height above the lidar (m);
  // its turn from facing the lidar about the vertical (yaw, rad, positive counter-clockwise seen
  // from above: its face turned to the lidar's right) and about its horizontal axis (pitch, rad,
  // positive: its face looking up, the top tipped back).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double distance = 0, bearing = 0, height = 0, yaw = 0, pitch = 0;
  // Whether the board faces the lidar (no yaw) and stands upright (no pitch). The turns it is
  // chosen from hold an exact 0; the tolerance, rad, only absorbs rounding.
  static constexpr double kStraightToleranceRad = 1e-9;
  bool FacesTheLidar() const { return std::abs(yaw) < kStraightToleranceRad; }
  bool Upright() const { return std::abs(pitch) < kStraightToleranceRad; }
  // Whether it stands straight ahead of the lidar as the sentences give its bearing, to the
  // degree: one that rounds to 0 would read "0 deg to the left".
  bool Ahead() const { return std::lround(std::abs(bearing) * 180 / M_PI) == 0; }
};

// "camera x (right)", "camera y (down)", "camera z (forward)".
const char* AxisName(int axis);

// `outline_radius`: how far from the circle's centre the target reaches in its plane (the ring's
// outer radius), which the image must hold whole; 0: the circle's own radius. Nullopt when the
// poses carry no detection covariances (the hint has nothing to scale), when fewer than 3 circles
// are used, or when no candidate lies inside the image.
std::optional<NextPoseHint> SuggestNextPose(const std::vector<PosePair>& used,
                                            const Rigid3& T_camera_lidar,
                                            const Eigen::Matrix<double, 6, 6>& covariance,
                                            const Intrinsics& camera, double outline_radius = 0);

// The information (6x6, over the covariance's perturbation) a circle pose adds: centre and
// normal residuals weighted by the given covariances (camera frame for the camera's, lidar frame
// for the lidar's). Also the used poses' own, for the part no pose can shrink.
Eigen::Matrix<double, 6, 6> CircleInformation(const Rigid3& T_camera_lidar,
                                              const Eigen::Vector3d& lidar_centre,
                                              const Eigen::Vector3d& lidar_normal,
                                              const Eigen::Matrix3d& centre_covariance_camera,
                                              const Eigen::Matrix3d& centre_covariance_lidar,
                                              const Eigen::Matrix3d& normal_covariance_camera,
                                              const Eigen::Matrix3d& normal_covariance_lidar);

}  // namespace ringcal::extrinsic
