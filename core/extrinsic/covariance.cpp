#include <Eigen/LU>
#include <array>
#include <cmath>

#include "extrinsic/consistency.h"
#include "extrinsic/matches.h"
#include "extrinsic/refine.h"
#include "geometry/rotation.h"

namespace ringcal::extrinsic {

namespace {

// Camera centres all scaled by (1 + b): t moves by b times the weighted mean camera centre.
void AddCameraScale(const std::vector<PosePair>& poses, const std::vector<double>& weights,
                    double camera_scale_sigma, Eigen::Matrix<double, 6, 6>* cov) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (w > 0)
      for (const FeaturePair& p : poses[i].features) mean += w * p.camera.centre, wsum += w;
  }
  if (wsum > 0) mean /= wsum;
  cov->block<3, 3>(3, 3) += camera_scale_sigma * camera_scale_sigma * mean * mean.transpose();
}

bool CircleCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                      const std::vector<double>& weights, double camera_scale_sigma,
                      Eigen::Matrix<double, 6, 6>* cov) {
  // Per pose: the centre residual e_c = c_cam - (R c_lid + t) and the normal residual
  // e_n = n_cam - R n_lid scaled by r / sqrt(2) (what a tilt moves the circle's points by, RMS).
  // With R = R0 exp([w]x): d(R x)/dw = -R0 [x]x, d/dt = I.
  double birge = 0;
  if (DetectionCovariance(poses, T, weights, cov, &birge)) {
    AddCameraScale(poses, weights, camera_scale_sigma, cov);
    return cov->allFinite();
  }
  const Eigen::Matrix3d R = T.RotationMatrix();
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  double sum2 = 0, wsum = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (w <= 0) continue;
    for (const FeaturePair& p : poses[i].features) {
      const double k = p.lidar.radius / std::sqrt(2.0);
      Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Zero();  // d(prediction)/d(w, t)
      J.block<3, 3>(0, 0) = -R * Skew(p.lidar.centre);
      J.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
      J.block<3, 3>(3, 0) = -k * R * Skew(p.lidar.normal);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = p.camera.centre - T * p.lidar.centre;
      e.tail<3>() = k * (p.camera.normal - R * p.lidar.normal);
      H += w * J.transpose() * J;
      sum2 += w * e.squaredNorm();
      wsum += w;
    }
  }
  // Degrees of freedom: 3 per centre and 2 per normal, less the 6 of the transform.
  const double dof = 5.0 * wsum - 6.0;
  if (dof <= 0) return false;
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(H);
  if (!lu.isInvertible()) return false;
  *cov = (sum2 / dof) * lu.inverse();
  AddCameraScale(poses, weights, camera_scale_sigma, cov);
  return cov->allFinite();
}

// With planes and edges: the leave-one-pose-out jackknife of the weighted least squares,
// linearised at the solution (the cluster-robust covariance known as CR3, the poses its
// clusters). A pose's residuals share its camera board's error and its lidar plane's, so they are
// not independent and the plain inverse of the information would be too small. The sandwich
// H^-1 (sum g g') H^-1 (g = a pose's J'Wr) takes the poses' own spread instead, with no noise
// model, but a pose's score pulls the solution toward itself, and with ten poses and six unknowns
// the sandwich came out 1.2 to 1.8 times too small over 20 simulated seeds
// (bench/sim_chessboard.cpp). Without pose g the solution moves by d_g = (H - H_g)^-1 g_g to
// first order; the jackknife covariance is (G-1)/G sum (d_g - mean d)(d_g - mean d)' over G poses.
bool SandwichCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                        const std::vector<double>& weights, int m, double min_scale, double tukey_c,
                        double camera_scale_sigma, Eigen::Matrix<double, 6, 6>* cov) {
  const std::vector<Match> matches = MatchFeatures(poses, T, m);
  const std::array<double, kMatchKinds> scale = NoiseScales(matches, T, min_scale);
  const Eigen::Matrix3d R = T.RotationMatrix();
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<Eigen::Matrix<double, 6, 6>> Hg(poses.size(), Eigen::Matrix<double, 6, 6>::Zero());
  std::vector<Eigen::Matrix<double, 6, 1>> g(poses.size(), Eigen::Matrix<double, 6, 1>::Zero());
  std::vector<bool> seen(poses.size(), false);
  for (const Match& mt : matches) {
    if (!weights.empty() && weights[mt.pose] <= 0) continue;  // a pose the solve set aside
    const double s = scale[static_cast<int>(mt.kind)];
    const Eigen::Vector3d r = mt.Residual(T);
    const double w = TukeyWeight(r.norm(), s, tukey_c) / (s * s);
    if (w <= 0) continue;
    // r = P (c - R exp([w]x) l - t): dr/dw = P R [l]x, dr/dt = -P.
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>() = mt.projector * R * Skew(mt.lidar);
    J.rightCols<3>() = -mt.projector;
    Hg[mt.pose] += w * J.transpose() * J;
    g[mt.pose] += w * J.transpose() * r;
    seen[mt.pose] = true;
  }
  for (const Eigen::Matrix<double, 6, 6>& h : Hg) H += h;
  // The poses' moves sum to about zero, so their spread has rank G - 1 at most: fewer than seven
  // poses leave it singular along some direction of the six.
  std::vector<Eigen::Matrix<double, 6, 1>> moves;
  for (size_t i = 0; i < poses.size(); ++i) {
    if (!seen[i]) continue;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> without(H - Hg[i]);
    if (!without.isInvertible()) return false;  // one pose alone holds a direction
    moves.push_back(without.solve(g[i]));
  }
  const double clusters = static_cast<double>(moves.size());
  if (clusters < 7) return false;
  Eigen::Matrix<double, 6, 1> mean_move = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& d : moves) mean_move += d / clusters;
  cov->setZero();
  for (const auto& d : moves) *cov += (d - mean_move) * (d - mean_move).transpose();
  *cov *= (clusters - 1) / clusters;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double count = 0;
  for (const PosePair& p : poses)
    for (const FeaturePair& f : p.features) mean += f.camera.centre, count += 1;
  mean /= std::max(1.0, count);
  cov->block<3, 3>(3, 3) += camera_scale_sigma * camera_scale_sigma * mean * mean.transpose();
  return cov->allFinite();
}

}  // namespace

bool ExtrinsicCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                         const std::vector<double>& weights, double camera_scale_sigma,
                         Eigen::Matrix<double, 6, 6>* cov, const RefineOptions& refine) {
  bool circles = true;
  for (const PosePair& p : poses)
    for (const FeaturePair& f : p.features)
      circles = circles && f.lidar.IsCircle() && f.camera.IsCircle();
  if (circles) return CircleCovariance(poses, T, weights, camera_scale_sigma, cov);
  return SandwichCovariance(poses, T, weights, refine.points_per_circle, refine.min_scale,
                            refine.tukey_c, camera_scale_sigma, cov);
}

}  // namespace ringcal::extrinsic
