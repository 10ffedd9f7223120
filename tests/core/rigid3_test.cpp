#include "geometry/rigid3.h"

#include <gtest/gtest.h>

#include "common/status.h"
#include "geometry/rotation.h"

namespace ringcal {
namespace {

Rigid3 Sample() {
  return Rigid3(MatrixFromRollPitchYaw(0.3, -0.2, 1.1), Eigen::Vector3d(0.5, -1.0, 2.0));
}

TEST(Rigid3, MapsPointsAsRTimesPPlusT) {
  const Rigid3 T = Sample();
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  const Eigen::Vector3d expected = T.RotationMatrix() * p + T.translation();
  EXPECT_LT((T * p - expected).norm(), 1e-12);
  EXPECT_TRUE((T.Matrix() * p.homogeneous()).head<3>().isApprox(expected, 1e-12));
}

TEST(Rigid3, InverseUndoesAndComposes) {
  const Rigid3 T_a_b = Sample();
  const Rigid3 T_b_c(MatrixFromRollPitchYaw(-0.7, 0.1, 0.2), Eigen::Vector3d(3, 1, -2));
  const Eigen::Vector3d p_c(0.2, -0.4, 5.0);
  EXPECT_LT(((T_a_b * T_b_c) * p_c - T_a_b * (T_b_c * p_c)).norm(), 1e-12);
  EXPECT_LT((T_a_b.Inverse() * (T_a_b * p_c) - p_c).norm(), 1e-12);
  EXPECT_TRUE((T_a_b * T_a_b.Inverse()).Matrix().isIdentity(1e-12));
}

TEST(Rigid3, FromMatrixRoundTripsAndRejectsNonRotations) {
  const Rigid3 T = Sample();
  auto back = Rigid3::FromMatrix(T.Matrix());
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_LT(RotationDistance(*back, T), 1e-12);
  EXPECT_LT(TranslationDistance(*back, T), 1e-15);

  Eigen::Matrix4d scaled = T.Matrix();
  scaled.topLeftCorner<3, 3>() *= 1.1;
  EXPECT_FALSE(Rigid3::FromMatrix(scaled).ok());

  Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
  reflection(2, 2) = -1;
  auto r = Rigid3::FromMatrix(reflection);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.code(), StatusCode::kBadValue) << r.message();

  Eigen::Matrix4d bottom = T.Matrix();
  bottom(3, 0) = 0.5;
  EXPECT_FALSE(Rigid3::FromMatrix(bottom).ok());
  Eigen::Matrix4d nan = T.Matrix();
  nan(0, 3) = std::nan("");
  EXPECT_FALSE(Rigid3::FromMatrix(nan).ok());
}

TEST(Rigid3, QuaternionIsCanonical) {
  const Rigid3 T(Eigen::Quaterniond(-0.5, 0.5, 0.5, 0.5), Eigen::Vector3d::Zero());
  EXPECT_GE(T.rotation().w(), 0.0);
  EXPECT_NEAR(T.rotation().norm(), 1.0, 1e-15);
}

TEST(Rigid3, DistancesMeasureRotationAndTranslation) {
  const Rigid3 a = Sample();
  const Rigid3 b = Rigid3(RotationZ(0.01), Eigen::Vector3d(0, 0, 0.003)) * a;
  EXPECT_NEAR(RotationDistance(a, b), 0.01, 1e-12);
  EXPECT_GT(TranslationDistance(a, b), 0.0);
}

}  // namespace
}  // namespace ringcal
