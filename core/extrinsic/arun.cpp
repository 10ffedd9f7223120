#include "extrinsic/arun.h"

#include "common/option_check.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace ringcal::extrinsic {

bool ArunOptions::Check(std::string* why) const {
  return OptionAtLeast(why, "normal_weight", normal_weight, 0);
}

StatusOr<Rigid3> ArunInitialGuess(const std::vector<PosePair>& poses, const ArunOptions& o) {
  // Every feature pair is a correspondence of centres and of normals (the ring: one a pose).
  std::vector<const FeaturePair*> pairs;
  for (const PosePair& p : poses)
    for (const FeaturePair& f : p.features) pairs.push_back(&f);
  const size_t n = pairs.size();
  if (n < 3 && !(o.normal_weight > 0 && n >= 2))
    return Status::Error(StatusCode::kTooFew,
                         "the initial guess needs 3 poses at least, got " + std::to_string(n));
  Eigen::Vector3d lbar = Eigen::Vector3d::Zero(), cbar = Eigen::Vector3d::Zero();
  for (const FeaturePair* p : pairs) lbar += p->lidar.centre, cbar += p->camera.centre;
  lbar /= static_cast<double>(n);
  cbar /= static_cast<double>(n);
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  // eq. 15
  double spread = 0;
  for (const FeaturePair* p : pairs) {
    sigma += (p->lidar.centre - lbar) * (p->camera.centre - cbar).transpose();
    spread += (p->lidar.centre - lbar).squaredNorm();
  }
  // Normals count like centres spread by the centres' own mean spread, so neither swamps.
  const double w = o.normal_weight * spread / static_cast<double>(n);
  for (const FeaturePair* p : pairs) sigma += w * p->lidar.normal * p->camera.normal.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);  // eq. 16
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (V * U.transpose()).determinant() < 0 ? -1.0 : 1.0;  // a reflection is not a rotation
  const Eigen::Matrix3d R = V * D * U.transpose();               // eq. 17
  const Eigen::Vector3d t = cbar - R * lbar;                     // eq. 18
  if (!R.allFinite() || !t.allFinite())
    return Status::Error(StatusCode::kNotDetermined, "the initial guess is not finite");
  return Rigid3(R, t);
}

}  // namespace ringcal::extrinsic
