#include "geometry/rigid3.h"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "geometry/rotation.h"

namespace ringcal {

namespace {
Eigen::Quaterniond Canonical(Eigen::Quaterniond q) {
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}
}  // namespace

Rigid3::Rigid3(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation)
    : rotation_(Canonical(rotation)), translation_(translation) {}

Rigid3::Rigid3(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
    : rotation_(Canonical(Eigen::Quaterniond(rotation))), translation_(translation) {}

StatusOr<Rigid3> Rigid3::FromMatrix(const Eigen::Matrix4d& m, double tolerance) {
  if (!m.allFinite())
    return Status::Error(StatusCode::kBadValue, "the transform holds NaN or infinite values");
  if (m.row(3).head<3>().cwiseAbs().maxCoeff() > tolerance || std::abs(m(3, 3) - 1.0) > tolerance)
    return Status::Error(StatusCode::kBadValue,
                         "the last row of the 4x4 transform is not [0 0 0 1]");
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  std::string why;
  if (!IsRotationMatrix(r, tolerance, &why)) return Status::Error(StatusCode::kBadValue, why);
  return Rigid3(NearestRotation(r), m.topRightCorner<3, 1>());
}

Eigen::Matrix4d Rigid3::Matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = RotationMatrix();
  m.topRightCorner<3, 1>() = translation_;
  return m;
}

Rigid3 Rigid3::Inverse() const {
  const Eigen::Quaterniond inv = rotation_.conjugate();
  return Rigid3(inv, -(inv * translation_));
}

Rigid3 Rigid3::operator*(const Rigid3& other) const {
  return Rigid3(rotation_ * other.rotation_, rotation_ * other.translation_ + translation_);
}

bool Rigid3::IsFinite() const {
  return rotation_.coeffs().allFinite() && translation_.allFinite();
}

std::string Rigid3::ToString() const {
  std::ostringstream s;
  s.precision(6);
  const Eigen::Vector3d rpy = RollPitchYawFromMatrix(RotationMatrix()) * (180.0 / M_PI);
  s << "t = [" << translation_.x() << ", " << translation_.y() << ", " << translation_.z()
    << "] m, rpy = [" << rpy.x() << ", " << rpy.y() << ", " << rpy.z() << "] deg";
  return s.str();
}

double RotationDistance(const Rigid3& a, const Rigid3& b) {
  return a.rotation().angularDistance(b.rotation());
}

double TranslationDistance(const Rigid3& a, const Rigid3& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace ringcal
