// The pose of a circle of known radius from its image (paper III-B): the closed form from the
// conic (eqs. 10-11, two solutions), the ambiguity resolved by the second, concentric circle,
// then a refinement that minimises the geometric distance of the edge points of both circles to
// the projected 3D circles (better than eq. 12-14's ellipse-parameter distance: it weighs every
// edge point, and partial arcs too).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ringcal {

struct CirclePose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // camera frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, toward the camera
};

// Both poses of a circle of `radius` whose image is the conic C (in normalised image
// coordinates, x^T C x = 0). Empty when C is not the image of a circle in front of the camera.
std::vector<CirclePose> CirclePosesFromConic(const Eigen::Matrix3d& normalised_conic,
                                             double radius);

struct RingPoseResult {
  bool ok = false;
  std::string why;         // when not ok
  CirclePose closed_form;  // from the outer conic, disambiguated by the inner one
  CirclePose refined;
  Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d normal_covariance = Eigen::Matrix3d::Zero();
  double rms_px = 0;  // edge points to the projected circles, pixels
};

// outer/inner: undistorted edge points in normalised image coordinates; fx, fy scale residuals
// to pixels. The conics come from ellipses fitted to the same points. The refinement uses the
// outer edge only unless refine_with_inner: on simulated images adding the inner edge made the
// centre worse (median 5.4 mm against 1.8 mm over 16 poses) although its edge points are as
// accurate as the outer ones (0.13 px); see issue 5's notes.
RingPoseResult EstimateRingPose(const std::vector<Eigen::Vector2d>& outer,
                                const std::vector<Eigen::Vector2d>& inner,
                                const Eigen::Matrix3d& outer_conic,
                                const Eigen::Matrix3d& inner_conic, double outer_radius,
                                double inner_radius, double fx, double fy,
                                bool refine_with_inner = false);

}  // namespace ringcal
