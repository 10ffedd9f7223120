// The lidar's side of the joint refinement (extrinsic/joint_refine.h): a lidar circle's centre
// and normal against the camera circle carried into the lidar frame, whitened by the lidar fit's
// covariance; and the small linear algebra around them.
#pragma once

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "camera/circle_model.h"

namespace ringcal::extrinsic::joint {

// Eigenvalues of a covariance below this fraction of its largest are its null directions (a unit
// normal's covariance has rank 2: nothing is measured along the normal itself).
constexpr double kNullFraction = 1e-6;

// A symmetric matrix's inverse square root, eigenvalues floored at `floor`; with `drop_null`, its
// null directions (kNullFraction) are left out.
inline Eigen::Matrix3d Whitening(const Eigen::Matrix3d& cov, double floor, bool drop_null) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (cov + cov.transpose()));
  const Eigen::Vector3d v = eig.eigenvalues();
  Eigen::Matrix3d w = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (drop_null && v(i) < kNullFraction * v.maxCoeff()) continue;
    const Eigen::Vector3d e = eig.eigenvectors().col(i);
    w += e * e.transpose() / std::sqrt(std::max(v(i), floor));
  }
  return w;
}

// The covariance of the parameter blocks `blocks` (of sizes `sizes`, in that order) as one matrix,
// from a Ceres covariance computed for every pair of them.
template <int N>
inline void GatherCovariance(ceres::Covariance& cov, const std::vector<const double*>& blocks,
                             const std::vector<int>& sizes, Eigen::Matrix<double, N, N>* out) {
  out->setZero();
  int row = 0;
  for (size_t a = 0; a < blocks.size(); ++a) {
    int col = row;
    for (size_t b = a; b < blocks.size(); ++b) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(sizes[a],
                                                                                   sizes[b]);
      cov.GetCovarianceBlock(blocks[a], blocks[b], block.data());
      out->block(row, col, sizes[a], sizes[b]) = block;
      out->block(col, row, sizes[b], sizes[a]) = block.transpose();
      col += sizes[b];
    }
    row += sizes[a];
  }
}

// An edge point (image pixels) against the projected circle, the intrinsics free with a radial
// distortion: k = fx, fy, cx, cy (one-focal: fx for both), d = k1, k2 (OpenCV's radial terms;
// held at 0 when not refined, where this is circle_model::EdgeWithIntrinsicsCost).
struct EdgeWithRadialCost {
  EdgeWithRadialCost(const Eigen::Vector2d& u, double radius, bool one_focal)
      : u_(u), r_(radius), one_focal_(one_focal) {}
  template <typename T>
  bool operator()(const T* k, const T* d, const T* c, const T* angles, const T* psi, T* res) const {
    T X[3];
    circle_model::Point(c, angles, r_, psi[0], X);
    const T x = X[0] / X[2], y = X[1] / X[2];
    const T r2 = x * x + y * y;
    const T radial = T(1) + d[0] * r2 + d[1] * r2 * r2;
    const T& fy = one_focal_ ? k[0] : k[1];
    res[0] = k[0] * x * radial + k[2] - T(u_.x());
    res[1] = fy * y * radial + k[3] - T(u_.y());
    return true;
  }
  Eigen::Vector2d u_;
  double r_;
  bool one_focal_;
};

// R^T x with R = R0 exp([w]x): exp(-[w]x) R0^T x.
template <typename T>
void IntoLidar(const Eigen::Matrix3d& R0, const T* w, const T* x, T* out) {
  T e[3];
  for (int i = 0; i < 3; ++i) e[i] = R0(0, i) * x[0] + R0(1, i) * x[1] + R0(2, i) * x[2];
  const T minus_w[3] = {-w[0], -w[1], -w[2]};
  ceres::AngleAxisRotatePoint(minus_w, e, out);
}

// The camera circle's centre carried into the lidar frame against the lidar's, whitened.
struct LidarCentreCost {
  Eigen::Matrix3d R0, W;
  Eigen::Vector3d l;
  template <typename T>
  bool operator()(const T* w, const T* t, const T* c, T* r) const {
    const T d[3] = {c[0] - t[0], c[1] - t[1], c[2] - t[2]};
    T f[3];
    IntoLidar(R0, w, d, f);
    for (int i = 0; i < 3; ++i) f[i] -= T(l(i));
    for (int i = 0; i < 3; ++i) r[i] = T(W(i, 0)) * f[0] + T(W(i, 1)) * f[1] + T(W(i, 2)) * f[2];
    return true;
  }
};

// The camera circle's normal carried into the lidar frame against the lidar's, whitened.
struct LidarNormalCost {
  Eigen::Matrix3d R0, W;
  Eigen::Vector3d n;
  template <typename T>
  bool operator()(const T* w, const T* angles, T* r) const {
    T axis[3], f[3];
    circle_model::Axis(angles, axis);
    IntoLidar(R0, w, axis, f);
    for (int i = 0; i < 3; ++i) f[i] -= T(n(i));
    for (int i = 0; i < 3; ++i) r[i] = T(W(i, 0)) * f[0] + T(W(i, 1)) * f[1] + T(W(i, 2)) * f[2];
    return true;
  }
};

}  // namespace ringcal::extrinsic::joint
