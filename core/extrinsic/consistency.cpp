#include "extrinsic/consistency.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include "geometry/rotation.h"

namespace ringcal::extrinsic {

namespace {

// The pseudo-inverse's floor: eigenvalues below this fraction of the largest are taken as the
// null direction of a unit normal's covariance (rank 2: a unit vector cannot move along itself).
constexpr double kRankTolerance = 1e-9;

// The pseudo-inverse of the symmetric S over its `rank` largest eigen-directions; false when S is
// not positive there.
bool PseudoInverse(const Eigen::Matrix3d& S, int rank, Eigen::Matrix3d* inverse) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
  const Eigen::Vector3d values = eig.eigenvalues();  // ascending
  if (!(values(2) > 0)) return false;
  inverse->setZero();
  for (int i = 3 - rank; i < 3; ++i) {
    if (!(values(i) > kRankTolerance * values(2))) return false;
    *inverse += eig.eigenvectors().col(i) * eig.eigenvectors().col(i).transpose() / values(i);
  }
  return true;
}

// One circle pair's residuals under T and their information (the inverse of their covariance):
// the centre's, and the normal's in the plane across the camera normal.
struct CircleTerms {
  Eigen::Vector3d dc, dn;
  Eigen::Matrix3d Wc, Wn;
};

// `shared`: with what every pose shares (the intrinsics' part and the relative depth error).
bool Terms(const FeaturePair& f, const Eigen::Matrix3d& R, const Rigid3& T, bool shared,
           double relative_depth_sigma, CircleTerms* t) {
  if (!f.lidar.IsCircle() || !f.camera.IsCircle()) return false;
  for (const Eigen::Matrix3d* m : {&f.lidar.centre_covariance, &f.lidar.normal_covariance,
                                   &f.camera.centre_covariance, &f.camera.normal_covariance})
    if (!(m->trace() > 0)) return false;  // zero: the detector gave none
  const Eigen::Vector3d c = f.camera.centre;
  Eigen::Matrix3d Sc = f.camera.centre_covariance + R * f.lidar.centre_covariance * R.transpose();
  if (shared)
    Sc += f.camera.shared_covariance +
          relative_depth_sigma * relative_depth_sigma * c * c.transpose();
  // Both unit normals move across themselves only: the difference lives in the plane across the
  // camera normal, where both covariances are taken.
  const Eigen::Vector3d n = f.camera.normal.normalized();
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::Matrix3d Sn = f.camera.normal_covariance + R * f.lidar.normal_covariance * R.transpose();
  if (shared) Sn += f.camera.shared_normal_covariance;
  Sn = across * Sn * across;
  if (!PseudoInverse(Sc, 3, &t->Wc) || !PseudoInverse(Sn, 2, &t->Wn)) return false;
  t->dc = c - T * f.lidar.centre;
  t->dn = across * (n - R * f.lidar.normal.normalized());
  return true;
}

}  // namespace

std::vector<PoseChiSquare> PoseChiSquares(const std::vector<PosePair>& poses, const Rigid3& T,
                                          double relative_depth_sigma) {
  const Eigen::Matrix3d R = T.RotationMatrix();
  std::vector<PoseChiSquare> out(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    double chi2 = 0;
    int dof = 0;
    bool known = !poses[i].features.empty();
    for (const FeaturePair& f : poses[i].features) {
      CircleTerms t;
      if (!Terms(f, R, T, true, relative_depth_sigma, &t)) {
        known = false;
        break;
      }
      chi2 += t.dc.dot(t.Wc * t.dc) + t.dn.dot(t.Wn * t.dn);
      dof += 5;
    }
    if (known) out[i] = {chi2, dof};
  }
  return out;
}

double ConsistencyLimit(int dof) {
  return boost::math::quantile(
      boost::math::complement(boost::math::chi_squared(dof), kConsistencyLevel));
}

std::optional<size_t> PoseOutlier(const std::vector<PoseChiSquare>& poses) {
  if (poses.empty()) return std::nullopt;
  std::vector<double> ratios;
  for (const PoseChiSquare& p : poses) {
    if (p.dof <= 0) return std::nullopt;
    ratios.push_back(p.chi2 / boost::math::median(boost::math::chi_squared(p.dof)));
  }
  std::vector<double> sorted = ratios;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double scale = std::max(1.0, sorted[sorted.size() / 2]);
  size_t worst = 0;
  for (size_t i = 1; i < poses.size(); ++i)
    if (ratios[i] > ratios[worst]) worst = i;
  const double level = kConsistencyLevel / static_cast<double>(poses.size());
  const double limit = boost::math::quantile(
      boost::math::complement(boost::math::chi_squared(poses[worst].dof), level));
  if (poses[worst].chi2 / scale > limit) return worst;
  return std::nullopt;
}

ConsistencyTest TestConsistency(const std::vector<PoseChiSquare>& poses) {
  ConsistencyTest t;
  for (const PoseChiSquare& p : poses) {
    if (p.dof == 0) return t;  // a pose without covariances: no test
    t.chi2 += p.chi2;
    t.dof += p.dof;
  }
  t.dof -= 6;  // the transform fitted to them
  if (t.dof <= 0) return t;
  t.tested = true;
  t.limit = ConsistencyLimit(t.dof);
  t.consistent = t.chi2 <= t.limit;
  return t;
}

ConsistencyTest TestConsistency(const std::vector<PosePair>& poses, const Rigid3& T,
                                double relative_depth_sigma) {
  return TestConsistency(PoseChiSquares(poses, T, relative_depth_sigma));
}

namespace {

// Gauss-Newton steps of the weighted solve at most, and the step (rad and m, summed) below which
// it has converged: a few steps from the refinement's transform, which is already close.
constexpr int kWeightedSolveSteps = 20;
constexpr double kWeightedSolveStep = 1e-10;
// The variance components' estimate: passes (each refines the redundancies the last factors
// give), and the degrees of freedom the detectors' own covariances count for (one pose's worth:
// with few poses the residuals alone would decide the factors on a handful of numbers).
constexpr int kVarianceComponentPasses = 5;
constexpr double kPriorDof = 5;

// The weighted solve's normal equations at T over the poses with a positive weight: H and g of
// the residuals weighed by the detections' covariances, and their chi-square with what the poses
// share counted too.
struct NormalEquations {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  double chi2_shared = 0;
  int circles = 0;
  // The same split into the centres' and the normals' parts (H with the detections' weights, the
  // chi-square and Hs with what the poses share counted), for their variance components.
  Eigen::Matrix<double, 6, 6> H_centres = Eigen::Matrix<double, 6, 6>::Zero(),
                              H_normals = H_centres;
  Eigen::Matrix<double, 6, 6> Hs_centres = H_centres, Hs_normals = H_centres;
  double chi2_centres = 0, chi2_normals = 0;
};

// False when a pose carries no covariance.
bool Accumulate(const std::vector<PosePair>& poses, const Rigid3& T,
                const std::vector<double>& weights, NormalEquations* n) {
  const Eigen::Matrix3d R = T.RotationMatrix();
  for (size_t i = 0; i < poses.size(); ++i) {
    if (!weights.empty() && weights[i] <= 0) continue;
    for (const FeaturePair& f : poses[i].features) {
      CircleTerms c, shared;
      if (!Terms(f, R, T, false, 0.0, &c) || !Terms(f, R, T, true, 0.0, &shared)) return false;
      // Predictions T l (centre) and R n (normal), with R = R0 exp([w]x): d/dw = -R0 [x]x.
      Eigen::Matrix<double, 3, 6> Jc = Eigen::Matrix<double, 3, 6>::Zero();
      Jc.leftCols<3>() = -R * Skew(f.lidar.centre);
      Jc.rightCols<3>() = Eigen::Matrix3d::Identity();
      Eigen::Matrix<double, 3, 6> Jn = Eigen::Matrix<double, 3, 6>::Zero();
      Jn.leftCols<3>() = -R * Skew(f.lidar.normal.normalized());
      n->H_centres += Jc.transpose() * c.Wc * Jc;
      n->H_normals += Jn.transpose() * c.Wn * Jn;
      n->Hs_centres += Jc.transpose() * shared.Wc * Jc;
      n->Hs_normals += Jn.transpose() * shared.Wn * Jn;
      n->g += Jc.transpose() * c.Wc * c.dc + Jn.transpose() * c.Wn * c.dn;
      n->chi2_centres += shared.dc.dot(shared.Wc * shared.dc);
      n->chi2_normals += shared.dn.dot(shared.Wn * shared.dn);
      ++n->circles;
    }
  }
  n->H = n->H_centres + n->H_normals;
  n->chi2_shared = n->chi2_centres + n->chi2_normals;
  return true;
}

}  // namespace

std::optional<Rigid3> WeightedCircleSolve(const std::vector<PosePair>& poses, const Rigid3& start,
                                          const std::vector<double>& weights) {
  Eigen::Matrix3d R = start.RotationMatrix();
  Eigen::Vector3d t = start.translation();
  for (int step = 0; step < kWeightedSolveSteps; ++step) {
    NormalEquations n;
    if (!Accumulate(poses, Rigid3(R, t), weights, &n) || n.circles < 2) return std::nullopt;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(n.H);
    if (!lu.isInvertible()) return std::nullopt;
    const Eigen::Matrix<double, 6, 1> d = lu.solve(n.g);
    if (!d.allFinite()) return std::nullopt;
    R = R * MatrixFromRotationVector(d.head<3>());
    t += d.tail<3>();
    if (d.norm() < kWeightedSolveStep) break;
  }
  return Rigid3(NearestRotation(R), t);
}

bool DetectionCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                         const std::vector<double>& weights, Eigen::Matrix<double, 6, 6>* cov,
                         double* birge) {
  NormalEquations n;
  if (!Accumulate(poses, T, weights, &n)) return false;
  const int dof = 5 * n.circles - 6;
  if (dof <= 0) return false;
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(n.H);
  if (!lu.isInvertible()) return false;
  // The scale from the residuals judged with what the poses share, which the session's
  // covariance adds to this one: without, an intrinsics error would be counted twice.
  *birge = std::sqrt(n.chi2_shared / dof);
  // One factor for the centres' covariances and one for the normals', each the chi-square of its
  // residuals over its redundancy (Foerstner's variance components, iterated), with the detectors'
  // own covariances counted as kPriorDof degrees of freedom for a factor of 1. A detector may state
  // one well and the other not: one common factor would widen the translation for the normals'
  // excess (on simulated rigs their chi-square ran 1.1-1.7 times their redundancy, the centres'
  // 0.4-1.2).
  double f_centres = 1, f_normals = 1;
  for (int pass = 0; pass < kVarianceComponentPasses; ++pass) {
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> scaled(n.Hs_centres / f_centres +
                                                               n.Hs_normals / f_normals);
    if (!scaled.isInvertible()) return false;
    const Eigen::Matrix<double, 6, 6> inv = scaled.inverse();
    const double r_centres = 3.0 * n.circles - (inv * n.Hs_centres).trace() / f_centres;
    const double r_normals = 2.0 * n.circles - (inv * n.Hs_normals).trace() / f_normals;
    f_centres = (n.chi2_centres + kPriorDof) / (std::max(0.0, r_centres) + kPriorDof);
    f_normals = (n.chi2_normals + kPriorDof) / (std::max(0.0, r_normals) + kPriorDof);
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> weighted(n.H_centres / f_centres +
                                                               n.H_normals / f_normals);
  if (!weighted.isInvertible()) return false;
  *cov = weighted.inverse();
  return cov->allFinite();
}

}  // namespace ringcal::extrinsic
