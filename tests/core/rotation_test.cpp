#include "geometry/rotation.h"

#include <gtest/gtest.h>

#include <random>

namespace ringcal {
namespace {

TEST(Rotation, RollPitchYawIsFixedAxisXyz) {
  // A yaw of 90 deg turns x into y; a roll of 90 deg turns y into z.
  EXPECT_TRUE((MatrixFromRollPitchYaw(0, 0, M_PI / 2) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((MatrixFromRollPitchYaw(M_PI / 2, 0, 0) * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // Composition order: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d r = MatrixFromRollPitchYaw(0.1, 0.2, 0.3);
  EXPECT_TRUE(r.isApprox(RotationZ(0.3) * RotationY(0.2) * RotationX(0.1), 1e-14));
}

TEST(Rotation, RollPitchYawRoundTripsOverRandomRotations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-M_PI, M_PI), half(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const double roll = u(rng), pitch = half(rng), yaw = u(rng);
    const Eigen::Vector3d rpy = RollPitchYawFromMatrix(MatrixFromRollPitchYaw(roll, pitch, yaw));
    EXPECT_NEAR(rpy.x(), roll, 1e-9);
    EXPECT_NEAR(rpy.y(), pitch, 1e-9);
    EXPECT_NEAR(rpy.z(), yaw, 1e-9);
  }
}

TEST(Rotation, RollPitchYawAtGimbalLockStillRebuildsTheMatrix) {
  const Eigen::Matrix3d r = MatrixFromRollPitchYaw(0.4, M_PI / 2, -0.3);
  const Eigen::Vector3d rpy = RollPitchYawFromMatrix(r);
  EXPECT_TRUE(MatrixFromRollPitchYaw(rpy.x(), rpy.y(), rpy.z()).isApprox(r, 1e-9));
}

TEST(Rotation, RotationVectorRoundTripsIncludingSmallAngles) {
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(1e-9, 0, 2e-9),
                                   Eigen::Vector3d(0, 0, 3.0)}) {
    const Eigen::Matrix3d r = MatrixFromRotationVector(w);
    EXPECT_LT((RotationVectorFromMatrix(r) - w).norm(), 1e-9) << w.transpose();
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
  }
}

TEST(Rotation, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_TRUE((Skew(a) * b).isApprox(a.cross(b)));
}

TEST(Rotation, NearestRotationProjectsAndExcludesReflections) {
  const Eigen::Matrix3d r = MatrixFromRollPitchYaw(0.2, 0.1, -0.4);
  Eigen::Matrix3d noisy = r;
  noisy(0, 1) += 1e-3;
  const Eigen::Matrix3d p = NearestRotation(noisy);
  std::string why;
  EXPECT_TRUE(IsRotationMatrix(p, 1e-12, &why)) << why;
  EXPECT_LT((p - r).norm(), 2e-3);
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(0, 0) = -1;
  EXPECT_NEAR(NearestRotation(reflection).determinant(), 1.0, 1e-12);
  EXPECT_FALSE(IsRotationMatrix(reflection, 1e-9, &why));
}

}  // namespace
}  // namespace ringcal
