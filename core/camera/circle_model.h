// The 3D circle of the camera-side costs: a centre, a normal given by two angles, and a point on
// the circle at angle psi. Templated for Ceres' automatic differentiation; shared by the ring
// pose refinement (intrinsics known) and the intrinsics refinement (intrinsics free).
#pragma once

#include <ceres/jet.h>

#include <cmath>

namespace ringcal::circle_model {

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

}  // namespace ringcal::circle_model
