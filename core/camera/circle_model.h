// The 3D circle of the camera-side costs: a centre, a normal given by two angles, and a point on
// the circle at angle psi. Templated for Ceres' automatic differentiation; shared by the ring
// pose refinement (intrinsics known) and the intrinsics refinement (intrinsics free).
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>

#include <cmath>

namespace ringcal::circle_model {

// The Huber scale of an edge point's residual in the costs below (px): the sub-pixel edges the
// detector keeps lie within a few tenths of a pixel of their ellipse, so beyond this a point is
// down-weighted as one that does not belong (what the edge inlier passes left).
constexpr double kEdgeHuberPx = 1.5;

// Unit normal from (elevation, azimuth).
template <typename T>
void Axis(const T* angles, T* n) {
  using std::cos;
  using std::sin;
  n[0] = cos(angles[0]) * cos(angles[1]);
  n[1] = cos(angles[0]) * sin(angles[1]);
  n[2] = sin(angles[0]);
}

// The camera-frame point c + r (cos(psi) e1 + sin(psi) e2) of the circle with centre c and normal
// given by `angles`; e1 is the camera's x axis made orthogonal to the normal, e2 = n x e1.
template <typename T>
void Point(const T* c, const T* angles, double radius, const T& psi, T* X) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  T n[3];
  Axis(angles, n);
  T e1[3] = {T(1) - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
  const T len = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (T& v : e1) v /= len;
  const T e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
                   n[0] * e1[1] - n[1] * e1[0]};
  const T cp = cos(psi) * T(radius), sp = sin(psi) * T(radius);
  for (int i = 0; i < 3; ++i) X[i] = c[i] + cp * e1[i] + sp * e2[i];
}

// An edge point (pixels) against the projected circle, with the intrinsics free: k = fx, fy, cx,
// cy (one-focal: fy unused, fx for both). Shared by the intrinsics refinement (camera alone) and
// the joint refinement with the lidar (extrinsic/joint_refine.h).
struct EdgeWithIntrinsicsCost {
  EdgeWithIntrinsicsCost(const Eigen::Vector2d& u, double radius, bool one_focal)
      : u_(u), r_(radius), one_focal_(one_focal) {}
  template <typename T>
  bool operator()(const T* k, const T* c, const T* angles, const T* psi, T* res) const {
    T X[3];
    circle_model::Point(c, angles, r_, psi[0], X);
    const T& fy = one_focal_ ? k[0] : k[1];
    res[0] = k[0] * X[0] / X[2] + k[2] - T(u_.x());
    res[1] = fy * X[1] / X[2] + k[3] - T(u_.y());
    return true;
  }
  Eigen::Vector2d u_;
  double r_;
  bool one_focal_;
};

}  // namespace ringcal::circle_model
