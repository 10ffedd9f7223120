// The pose of a circle of known radius from its image (paper III-B): the closed form from the
// conic (eqs. 10-11, two solutions), the ambiguity resolved by the second, concentric circle,
// then a refinement that minimises the geometric distance of the edge points of both circles to
// the projected 3D circles (better than eq. 12-14's ellipse-parameter distance: it weighs every
// edge point, and partial arcs too).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/verdict.h"

namespace ringcal {

struct CirclePose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // camera frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, toward the camera
};

// Both poses of a circle of `radius` whose image is the conic C (in normalised image
// coordinates, x^T C x = 0). Empty when C is not the image of a circle in front of the camera.
std::vector<CirclePose> CirclePosesFromConic(const Eigen::Matrix3d& normalised_conic,
                                             double radius);

// The closed form of the ring (eqs. 10-11 on the outer conic), the two-fold ambiguity resolved by
// the inner, concentric circle; nullopt when either conic is not the image of a circle.
std::optional<CirclePose> ClosedFormRingPose(const Eigen::Matrix3d& outer_conic,
                                             const Eigen::Matrix3d& inner_conic,
                                             double outer_radius, double inner_radius);

// The (elevation, azimuth) angles of circle_model::Axis for a unit normal.
void NormalToAngles(const Eigen::Vector3d& normal, double* angles);
// The angle psi of circle_model::Point at which the ray through the normalised image point x
// meets the circle's plane: the starting value of that edge point's parameter.
double CircleAngleOfRay(const CirclePose& pose, const Eigen::Vector2d& x);

struct RingPoseResult : Verdict {
  CirclePose closed_form;  // from the outer conic, disambiguated by the inner one
  CirclePose refined;
  Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d normal_covariance = Eigen::Matrix3d::Zero();
  double rms_px = 0;  // edge points to the projected circles, pixels
  // The inner edge's radius on the refined circle's plane (median over its points, m): where the
  // rays through them meet the plane, from the centre. The target's inner radius when the
  // manifest's radii are those of the board; their ratio off when one of them is not.
  double inner_radius_measured = 0;
  double inner_radius_sigma = 0;  // its standard error, from the points' spread (m)
};

// outer/inner: undistorted edge points in normalised image coordinates; fx, fy scale residuals
// to pixels. The conics come from ellipses fitted to the same points. The refinement uses the
// outer edge only unless refine_with_inner. With the intrinsics known, the outer edge alone
// already fixes the pose (its geometric ellipse fit and the closed form are the optimum), and the
// inner edge adds nothing measurable: over 160 simulated poses the centre error was median 1.98
// against 2.04 mm, 95th percentile 10.15 against 9.29 mm (ringcal_bench_camera 20 8). The inner
// edge carries the information about the intrinsics instead (camera/target_intrinsics.h).
RingPoseResult EstimateRingPose(const std::vector<Eigen::Vector2d>& outer,
                                const std::vector<Eigen::Vector2d>& inner,
                                const Eigen::Matrix3d& outer_conic,
                                const Eigen::Matrix3d& inner_conic, double outer_radius,
                                double inner_radius, double fx, double fy,
                                bool refine_with_inner = false);

}  // namespace ringcal
