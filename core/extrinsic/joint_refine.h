// The camera's intrinsics and the transform refined together (`--camera-model joint`). The ring
// images alone determine the focal lengths and the principal point worst against each circle's
// depth; the lidar measures that depth in metres. Once the transform is roughly known (a first
// solve with the intrinsics from the rings), one least-squares problem over the intrinsics, the
// transform and every pose's circle in the camera frame takes:
//   - every edge point of both ring edges against the projected circle, in pixels (as the
//     intrinsics refinement of camera/target_intrinsics.h), weighted by the edges' own noise: the
//     RMS of the residuals, inflated by their correlation along each contour;
//   - each pose's lidar circle, centre and normal, against the camera circle carried into the
//     lidar frame, whitened by the lidar fit's covariance (scaled up when the residuals show it
//     too small). The lidar fit does not depend on the camera, so its centre and normal with
//     their covariance stand, to first order, for its border and board points.
// Huber losses on both. The covariance of the whole problem gives the intrinsics' 1-sigma with
// the lidar's help and the transform's with the intrinsics' part in it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "camera/intrinsics.h"
#include "camera/target_intrinsics.h"
#include "common/verdict.h"
#include "domain/target.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

struct JointPose {
  RingView view;  // the ring's ellipses and edge points, pixels of the distortion-free camera
  Eigen::Vector3d lidar_centre = Eigen::Vector3d::Zero();  // lidar frame, m
  Eigen::Vector3d lidar_normal = Eigen::Vector3d::Zero();  // unit
  Eigen::Matrix3d lidar_centre_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d lidar_normal_covariance = Eigen::Matrix3d::Zero();
};

struct JointOptions {
  bool one_focal = false;             // fx = fy
  bool principal_point_held = false;  // held at the initial intrinsics' value
  // Radial distortion refined too: 0 (none), 1 (k1) or 2 (k1, k2), from zero. The edge points are
  // then the image's own pixels (the initial intrinsics have no distortion).
  int radial_terms = 0;
  double outer_radius = kDefaultRingOuterRadius;  // m, the ring's edges
  double inner_radius = kDefaultRingInnerRadius;
  int max_iterations = 100;  // Ceres' iterations at most over the whole joint problem
  bool Check(std::string* why) const;
};

// Poses the joint problem needs at least: the intrinsics add up to 6 unknowns to the transform's
// 6, and each pose's lidar circle gives 5 equations (centre 3, normal 2) beside its camera circle.
inline constexpr int kMinJointPoses = 4;
// The radial terms it refines at most (k1, k2).
inline constexpr int kMaxJointRadialTerms = 2;

struct JointResult : Verdict {
  Intrinsics intrinsics;
  Rigid3 T_camera_lidar;
  // Of fx, fy, cx, cy (one-focal: fy = fx; held entries 0), pixels^2.
  Eigen::Matrix4d intrinsics_covariance = Eigen::Matrix4d::Zero();
  Eigen::Vector4d intrinsics_sigma = Eigen::Vector4d::Zero();
  // Of k1, k2 when refined (intrinsics.distortion is then k1, k2, 0, 0), else 0.
  Eigen::Vector2d distortion_sigma = Eigen::Vector2d::Zero();
  // Of T over [rotation vector of a right perturbation (rad), translation (m)] (io/result.h's
  // convention), the intrinsics' part included.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double edge_rms_px = 0;     // RMS distance of the edge points to the projected circles
  double edge_inflation = 1;  // how much their correlation along the contours inflates variances
  // The lidar's whitened residuals' RMS per degree of freedom (their count less the leverage),
  // by which the lidar fit's covariance was scaled (1: it is right; the scale applied is never
  // below 1).
  double lidar_scale = 1;
  int poses = 0;
};

// `initial`: the intrinsics from the rings (pinhole, no distortion); `T0` the transform solved
// with them. Needs kMinJointPoses poses or more.
JointResult RefineIntrinsicsWithLidar(const std::vector<JointPose>& poses,
                                      const Intrinsics& initial, const Rigid3& T0,
                                      const JointOptions& options);

// d^T V^+ d, chi-square with `dof` degrees of freedom (the rank of V, eigenvalues below a
// thousandth of its largest counted as zero) when d is zero-mean Gaussian with covariance V.
double DifferenceStatistic(const Eigen::Vector4d& d, const Eigen::Matrix4d& covariance, int* dof);

// Hausman's test of the joint estimate against the rings-only one: the rings-only estimate is
// consistent but less efficient, so their difference has covariance cov_rings - cov_joint when
// both models are right. The DifferenceStatistic over the intrinsics `cov_rings` leaves free.
double HausmanStatistic(const Intrinsics& rings, const Eigen::Matrix4d& cov_rings,
                        const Intrinsics& joint, const Eigen::Matrix4d& cov_joint, int* dof);

}  // namespace ringcal::extrinsic
