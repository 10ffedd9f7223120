// Rotation conventions, written once, next to the code that implements them.
//
// Quaternion (x, y, z, w): Hamilton convention, as Eigen, ROS (geometry_msgs/Quaternion), tf2 and
//   the result file's "quaternion_xyzw" use it; R(q) rotates vectors (active rotation).
// Rotation vector (axis * angle, radians): R = exp([w]_x); the covariance of the result is over a
//   right perturbation R * exp([dw]_x).
// Roll, pitch, yaw (radians): rotations about the FIXED axes X, then Y, then Z, that is
//     R = Rz(yaw) * Ry(pitch) * Rx(roll),
//   the convention of URDF <origin rpy="...">, of ROS tf's setRPY and of ROS 1's
//   static_transform_publisher "x y z yaw pitch roll" form (note the argument order there).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace ringcal {

// Elementary rotations about the x, y and z axes by `angle` radians.
Eigen::Matrix3d RotationX(double angle);
Eigen::Matrix3d RotationY(double angle);
Eigen::Matrix3d RotationZ(double angle);

Eigen::Matrix3d MatrixFromRollPitchYaw(double roll, double pitch, double yaw);
// (roll, pitch, yaw) with pitch in [-pi/2, pi/2]. At gimbal lock (|pitch| = pi/2) roll is set to 0
// and yaw carries the whole rotation about the vertical.
Eigen::Vector3d RollPitchYawFromMatrix(const Eigen::Matrix3d& r);

Eigen::Matrix3d MatrixFromRotationVector(const Eigen::Vector3d& w);
Eigen::Vector3d RotationVectorFromMatrix(const Eigen::Matrix3d& r);

// Skew-symmetric cross-product matrix: Skew(a) * b = a x b.
Eigen::Matrix3d Skew(const Eigen::Vector3d& a);

// True when r is orthonormal with determinant +1 to within `tolerance`; otherwise *why says how
// it fails.
bool IsRotationMatrix(const Eigen::Matrix3d& r, double tolerance, std::string* why);
// The rotation closest to m in the Frobenius norm (SVD projection, reflection excluded).
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m);

}  // namespace ringcal
