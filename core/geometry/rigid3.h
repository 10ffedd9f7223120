// Rigid3: the one rigid-transform type of ringcal.
//
// Naming rule (used everywhere, in code and in files): a transform named T_<to>_<from> maps a
// point given in frame <from> into frame <to>:
//
//     p_camera = T_camera_lidar * p_lidar = R * p_lidar + t
//
// so T_camera_lidar holds the paper's Phi (R) and Delta (t) of eq. 3. Frames chain like
// fractions: T_a_c = T_a_b * T_b_c, and T_b_a = T_a_b.Inverse(). Read as a pose, T_camera_lidar is
// also the pose of the lidar in the camera frame: t is the lidar origin seen from the camera.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "common/status.h"

namespace ringcal {

// How far a transform read from a file may be from an exact one: its rotation from orthonormal
// (largest entry of R^T R - I), a quaternion from unit norm, and a file's redundant copies
// (translation in m, rotation in rad) from each other. A file written with 7 significant digits,
// as some tools write, is within it.
inline constexpr double kReadTolerance = 1e-6;

class Rigid3 {
 public:
  Rigid3() = default;  // identity
  Rigid3(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation);
  Rigid3(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

  static Rigid3 Identity() { return Rigid3(); }
  // From a 4x4 homogeneous matrix. The rotation block must be orthonormal with det +1 to within
  // `tolerance` (max abs entry of R^T R - I); it is then re-orthonormalised exactly. The last row
  // must be [0 0 0 1].
  static StatusOr<Rigid3> FromMatrix(const Eigen::Matrix4d& m, double tolerance = kReadTolerance);

  const Eigen::Quaterniond& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  Eigen::Matrix3d RotationMatrix() const { return rotation_.toRotationMatrix(); }
  Eigen::Matrix4d Matrix() const;

  Rigid3 Inverse() const;
  Rigid3 operator*(const Rigid3& other) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return rotation_ * p + translation_; }

  bool IsFinite() const;
  std::string ToString() const;  // one line, for logs

 private:
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();  // unit norm, w >= 0
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
};

// Angle of the relative rotation between a and b, in radians, in [0, pi].
double RotationDistance(const Rigid3& a, const Rigid3& b);
// Distance between the translations of a and b, in metres.
double TranslationDistance(const Rigid3& a, const Rigid3& b);

}  // namespace ringcal
