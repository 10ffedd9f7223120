#include "extrinsic/arun.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace ringcal::extrinsic {

std::vector<Eigen::Vector3d> SampleCircle(const Circle3& c, int m) {
  const Eigen::Vector3d n = c.normal.normalized();
  // Gram-Schmidt: the axis least aligned with n, made orthogonal to it.
  Eigen::Vector3d seed = Eigen::Vector3d::UnitX();
  if (std::abs(n.x()) > std::abs(n.y())) seed = Eigen::Vector3d::UnitY();
  if (std::abs(n.dot(seed)) > std::abs(n.z())) seed = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u = (seed - seed.dot(n) * n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    const double a = 2 * M_PI * k / m;
    pts.push_back(c.centre + c.radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return pts;
}

StatusOr<Rigid3> ArunInitialGuess(const std::vector<PosePair>& poses, const ArunOptions& o) {
  const size_t n = poses.size();
  if (n < 3 && !(o.normal_weight > 0 && n >= 2))
    return Status::Error("the initial guess needs 3 poses at least, got " + std::to_string(n));
  Eigen::Vector3d lbar = Eigen::Vector3d::Zero(), cbar = Eigen::Vector3d::Zero();
  for (const PosePair& p : poses) lbar += p.lidar.centre, cbar += p.camera.centre;
  lbar /= static_cast<double>(n);
  cbar /= static_cast<double>(n);
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  // eq. 15
  double spread = 0;
  for (const PosePair& p : poses) {
    sigma += (p.lidar.centre - lbar) * (p.camera.centre - cbar).transpose();
    spread += (p.lidar.centre - lbar).squaredNorm();
  }
  // Normals count like centres spread by the centres' own mean spread, so neither swamps.
  const double w = o.normal_weight * spread / static_cast<double>(n);
  for (const PosePair& p : poses) sigma += w * p.lidar.normal * p.camera.normal.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);  // eq. 16
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (V * U.transpose()).determinant() < 0 ? -1.0 : 1.0;  // a reflection is not a rotation
  const Eigen::Matrix3d R = V * D * U.transpose();               // eq. 17
  const Eigen::Vector3d t = cbar - R * lbar;                     // eq. 18
  if (!R.allFinite() || !t.allFinite()) return Status::Error("the initial guess is not finite");
  return Rigid3(R, t);
}

}  // namespace ringcal::extrinsic
