#include "geometry/rotation.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace ringcal {

// sin(pitch) this close to +-1 is gimbal lock: roll and yaw are then one angle.
constexpr double kGimbalLock = 1e-12;

Eigen::Matrix3d RotationX(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d RotationY(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d RotationZ(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d MatrixFromRollPitchYaw(double roll, double pitch, double yaw) {
  return RotationZ(yaw) * RotationY(pitch) * RotationX(roll);
}

Eigen::Vector3d RollPitchYawFromMatrix(const Eigen::Matrix3d& r) {
  // r = Rz(y) Ry(p) Rx(r): r(2,0) = -sin(p), r(2,1) = cos(p) sin(r), r(2,2) = cos(p) cos(r),
  // r(1,0) = sin(y) cos(p), r(0,0) = cos(y) cos(p).
  const double sp = std::clamp(-r(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sp);
  if (std::abs(sp) > 1.0 - kGimbalLock) {
    // Gimbal lock: only yaw - sign(p) * roll is defined; put it all in yaw.
    const double yaw = std::atan2(-r(0, 1), r(1, 1));
    return {0.0, pitch, yaw};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d MatrixFromRotationVector(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + Skew(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Eigen::Vector3d RotationVectorFromMatrix(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

bool IsRotationMatrix(const Eigen::Matrix3d& r, double tolerance, std::string* why) {
  if (!r.allFinite()) {
    if (why) *why = "the rotation holds NaN or infinite values";
    return false;
  }
  const double err = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > tolerance) {
    if (why) {
      std::ostringstream s;
      s << "the rotation block is not orthonormal (R^T R differs from I by " << err << ")";
      *why = s.str();
    }
    return false;
  }
  if (r.determinant() < 0) {
    if (why) *why = "the rotation block is a reflection (determinant -1), not a rotation";
    return false;
  }
  return true;
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace ringcal
