// Cost functors of the known-radius 3D circle fit (paper eqs. 7-8), templated for Ceres' automatic
// differentiation. Parameters: the centre C (3) and the axis angles (alpha, beta) (2), with the
// axis N(alpha, beta) = [cos(alpha) cos(beta), cos(alpha) sin(beta), sin(alpha)]: alpha is the
// axis' elevation over the lidar's x-y plane, beta its azimuth from x. A board facing the lidar has
// alpha near 0 and beta near pi, far from the parameterisation's singularity at alpha = +-90 deg.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>

namespace ringcal::lidar {

template <typename T>
void CircleAxis(const T* angles, T* n) {
  n[0] = ceres::cos(angles[0]) * ceres::cos(angles[1]);
  n[1] = ceres::cos(angles[0]) * ceres::sin(angles[1]);
  n[2] = ceres::sin(angles[0]);
}

// A border point P is where its beam (from the lidar, at the origin, through P) crossed the board
// at the hole's edge: on the circle's plane by construction (lidar/hole_border.h puts it there),
// so it tells nothing across the plane. Its residual is eq. 8 at the beam's crossing of the
// candidate plane X = (N . C / N . D) D: Pi2 = |N x (X - C)| - r, over sigma. Eq. 7's distance to
// the plane (Pi1) of a point projected onto the plane of the previous fit would hold the plane to
// that fit with the border's small sigma (a few mm, where the board's points have the range noise)
// and count that as information: the 4-layer lidar's normals came out 0.39 deg median off, their
// median error 1.14 times their own 1-sigma (an honest 1-sigma gives about 0.8).
template <typename T>
void BorderResidual(const Eigen::Vector3d& p, const T* centre, const T* angles, const T& radius,
                    double sigma, T* residual) {
  T n[3];
  CircleAxis(angles, n);
  const Eigen::Vector3d dir = p.normalized();
  const T along = n[0] * T(dir.x()) + n[1] * T(dir.y()) + n[2] * T(dir.z());
  const T reach = (n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2]) / along;
  const T d[3] = {reach * T(dir.x()) - centre[0], reach * T(dir.y()) - centre[1],
                  reach * T(dir.z()) - centre[2]};
  const T cross[3] = {n[1] * d[2] - n[2] * d[1], n[2] * d[0] - n[0] * d[2],
                      n[0] * d[1] - n[1] * d[0]};
  // The tiny constant keeps the derivative of the square root finite on the axis itself.
  const T axis_distance =
      ceres::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2] + T(1e-18));
  residual[0] = (axis_distance - radius) / T(sigma);
}

struct CircleBorderCost {
  CircleBorderCost(const Eigen::Vector3d& p, double radius, double sigma)
      : p_(p), radius_(radius), sigma_(sigma) {}

  template <typename T>
  bool operator()(const T* centre, const T* angles, T* residual) const {
    BorderResidual(p_, centre, angles, T(radius_), sigma_, residual);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& p, double radius, double sigma) {
    return new ceres::AutoDiffCostFunction<CircleBorderCost, 1, 3, 2>(
        new CircleBorderCost(p, radius, sigma));
  }

 private:
  Eigen::Vector3d p_;
  double radius_, sigma_;
};

// The same with the radius free (a third parameter block), to tell a wrong target size.
struct FreeRadiusBorderCost {
  FreeRadiusBorderCost(const Eigen::Vector3d& p, double sigma) : p_(p), sigma_(sigma) {}

  template <typename T>
  bool operator()(const T* centre, const T* angles, const T* radius, T* residual) const {
    BorderResidual(p_, centre, angles, radius[0], sigma_, residual);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& p, double sigma) {
    return new ceres::AutoDiffCostFunction<FreeRadiusBorderCost, 1, 3, 2, 1>(
        new FreeRadiusBorderCost(p, sigma));
  }

 private:
  Eigen::Vector3d p_;
  double sigma_;
};

// A board point P measured along the unit beam direction D (P / |P| for a lidar at the origin):
// the signed distance along the beam from P to the circle's plane, N . (P - C) / (N . D), over
// sigma. The noise of a lidar lies along its beams, so this is the maximum-likelihood plane fit;
// the orthogonal distance would tilt the plane (a board pitched by 20 deg seen by 4 layers comes
// out 2-3 deg off with 2 cm of range noise). The board's points, hundreds of them, pin the
// circle's plane, and so its normal, far better than the border alone.
template <typename T>
T AlongBeamToPlane(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const T* centre,
                   const T* angles) {
  T n[3];
  CircleAxis(angles, n);
  const T along = n[0] * T(d.x()) + n[1] * T(d.y()) + n[2] * T(d.z());
  return (n[0] * (T(p.x()) - centre[0]) + n[1] * (T(p.y()) - centre[1]) +
          n[2] * (T(p.z()) - centre[2])) /
         along;
}

struct BoardPlaneCost {
  BoardPlaneCost(const Eigen::Vector3d& p, double sigma)
      : p_(p), d_(p.normalized()), sigma_(sigma) {}

  template <typename T>
  bool operator()(const T* centre, const T* angles, T* residual) const {
    residual[0] = AlongBeamToPlane(p_, d_, centre, angles) / T(sigma_);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& p, double sigma) {
    return new ceres::AutoDiffCostFunction<BoardPlaneCost, 1, 3, 2>(new BoardPlaneCost(p, sigma));
  }

 private:
  Eigen::Vector3d p_, d_;
  double sigma_;
};

// A dark board point (the black ring, lidar/dark_returns.h): the same, less the dark returns'
// range bias (a third parameter block, m, + when they are read long), so that they still tell
// the plane's tilt without pulling it back.
struct DarkBoardPlaneCost {
  DarkBoardPlaneCost(const Eigen::Vector3d& p, double sigma)
      : p_(p), d_(p.normalized()), sigma_(sigma) {}

  template <typename T>
  bool operator()(const T* centre, const T* angles, const T* bias, T* residual) const {
    residual[0] = (AlongBeamToPlane(p_, d_, centre, angles) - bias[0]) / T(sigma_);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& p, double sigma) {
    return new ceres::AutoDiffCostFunction<DarkBoardPlaneCost, 1, 3, 2, 1>(
        new DarkBoardPlaneCost(p, sigma));
  }

 private:
  Eigen::Vector3d p_, d_;
  double sigma_;
};

}  // namespace ringcal::lidar
