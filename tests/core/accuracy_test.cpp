// The accuracy statement (the 1-sigma restated at ranges, the leave-one-out prediction) and the
// next-pose hint, on covariances and poses whose answers follow from first principles.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "camera/projection.h"
#include "extrinsic/accuracy.h"
#include "extrinsic/next_pose.h"
#include "extrinsic/pose_pair.h"
#include "sim/simulation_options.h"

namespace ringcal::extrinsic {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr double kDeg = M_PI / 180.0;

Intrinsics Pinhole() {
  Intrinsics k;
  k.fx = k.fy = 800;
  k.cx = 319.5;
  k.cy = 239.5;
  k.image_width = 640;
  k.image_height = 480;
  return k;
}

Mat6 TranslationOnly(double sigma) {
  Mat6 c = Mat6::Zero();
  c.bottomRightCorner<3, 3>() = sigma * sigma * Eigen::Matrix3d::Identity();
  return c;
}

TEST(RangeMisplacement, TranslationErrorShrinksInTheImageWithRangeAndStaysOnTheRay) {
  const Rigid3 T = sim::SimulationOptions::Paper().T_camera_lidar;
  const double sigma = 0.01;  // m on each axis
  const auto m = RangeMisplacement(T, TranslationOnly(sigma), Pinhole());
  ASSERT_EQ(m.size(), kAccuracyRanges.size());
  for (size_t i = 0; i < m.size(); ++i) {
    // Across a ray, two of the three axes' errors: sqrt(2) sigma, at any range.
    EXPECT_NEAR(m[i].ray_m, std::sqrt(2.0) * sigma, 1e-6) << m[i].range;
    // In the image, f sigma sqrt(2) / r on the axis; a little more towards the corners, where the
    // same shift moves a pixel farther.
    const double on_axis = 800 * sigma * std::sqrt(2.0) / m[i].range;
    EXPECT_GT(m[i].image_px, on_axis);
    EXPECT_LT(m[i].image_px, 1.3 * on_axis);
  }
  EXPECT_NEAR(m[0].image_px / m[1].image_px, 2.0, 1e-6);  // 5 m against 10 m
}

TEST(RangeMisplacement, RotationErrorGrowsAlongTheRayAndStaysInTheImage) {
  const Rigid3 T = sim::SimulationOptions::Paper().T_camera_lidar;
  Mat6 c = Mat6::Zero();
  c.topLeftCorner<3, 3>() = std::pow(1e-3, 2) * Eigen::Matrix3d::Identity();  // 1 mrad
  const auto m = RangeMisplacement(T, c, Pinhole());
  ASSERT_EQ(m.size(), 4u);
  // The lidar origin is ~2 m from the camera: far off, a rotation error is an angle.
  EXPECT_NEAR(m[3].ray_m / m[2].ray_m, 50.0 / 20.0, 0.3);
  EXPECT_NEAR(m[3].image_px, m[2].image_px, 0.15 * m[2].image_px);
  // About f sqrt(2) mrad on the axis (two of three axes across it): 1.1 px.
  EXPECT_GT(m[3].image_px, 0.8 * 800 * std::sqrt(2.0) * 1e-3);
  EXPECT_LT(m[3].image_px, 1.5 * 800 * std::sqrt(2.0) * 1e-3);
}

TEST(RangeMisplacement, ScalesWithTheSigmaBothWays) {
  const Rigid3 T = sim::SimulationOptions::Paper().T_camera_lidar;
  const auto small = RangeMisplacement(T, TranslationOnly(0.001), Pinhole());
  const auto large = RangeMisplacement(T, TranslationOnly(0.01), Pinhole());
  ASSERT_EQ(small.size(), large.size());
  for (size_t i = 0; i < small.size(); ++i) {
    EXPECT_NEAR(large[i].image_px / small[i].image_px, 10.0, 1e-6);
    EXPECT_NEAR(large[i].ray_m / small[i].ray_m, 10.0, 1e-6);
  }
}

TEST(PredictionAccuracy, RmsOfTheCentresIn3dAndInTheImage) {
  const Intrinsics k = Pinhole();
  std::vector<Prediction> p(2);
  p[0].measured = {0, 0, 5};
  p[0].predicted = {0.003, 0, 5};  // 3 mm across the ray at 5 m: 800 * 0.003 / 5 = 0.48 px
  p[1].measured = {0.5, 0, 5};
  p[1].predicted = {0.5, 0, 5.004};  // 4 mm along (almost) the ray: hardly moves in the image
  const Accuracy a = PredictionAccuracy(p, &k);
  EXPECT_EQ(a.predicted_poses, 2);
  EXPECT_NEAR(a.prediction_rms, std::sqrt((9.0 + 16.0) / 2) * 1e-3, 1e-9);
  const double px1 = (ProjectPoint(k, p[1].predicted) - ProjectPoint(k, p[1].measured)).norm();
  EXPECT_LT(px1, 0.1);
  EXPECT_NEAR(a.prediction_px_rms, std::sqrt((0.48 * 0.48 + px1 * px1) / 2), 1e-6);
  EXPECT_EQ(PredictionAccuracy({}, &k).predicted_poses, 0);
}

// A circle pose of the paper's rig at `centre` (lidar frame) facing the lidar, with covariances
// of the model the hint assumes: the camera's centre 2 mm across its ray and 2 mm a metre along
// it, the lidar's 4 mm, the normals 1 degree.
PosePair ModelPose(const Rigid3& T, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d normal = -Eigen::Vector3d(centre.x(), centre.y(), 0).normalized();
  PosePair p = CirclePair("p", {centre, normal, 0.25}, {T * centre, T.rotation() * normal, 0.25});
  Feature& c = p.features.front().camera;
  Feature& l = p.features.front().lidar;
  const Eigen::Vector3d ray = c.centre.normalized();
  const double depth = 0.002 * c.centre.norm();
  c.centre_covariance = 4e-6 * (Eigen::Matrix3d::Identity() - ray * ray.transpose()) +
                        depth * depth * ray * ray.transpose();
  l.centre_covariance = 16e-6 * Eigen::Matrix3d::Identity();
  const double n2 = std::pow(1.0 * kDeg, 2);
  c.normal_covariance = n2 * (Eigen::Matrix3d::Identity() - c.normal * c.normal.transpose());
  l.normal_covariance = n2 * (Eigen::Matrix3d::Identity() - l.normal * l.normal.transpose());
  return p;
}

Mat6 Information(const Rigid3& T, const PosePair& p) {
  const FeaturePair& f = p.features.front();
  return CircleInformation(T, f.lidar.centre, f.lidar.normal, f.camera.centre_covariance,
                           f.lidar.centre_covariance, f.camera.normal_covariance,
                           f.lidar.normal_covariance);
}

double WorstTranslationSigma(const Mat6& cov) {
  return cov.diagonal().tail<3>().cwiseSqrt().maxCoeff();
}

TEST(NextPose, SuggestsAPlacementThatBeatsRepeatingTheClusterOfPoses) {
  const Rigid3 T = sim::SimulationOptions::Paper().T_camera_lidar;
  const Intrinsics k = Pinhole();
  // Four poses close together, 5-6 m out and a little to the right.
  std::vector<PosePair> used;
  for (const Eigen::Vector3d& c :
       {Eigen::Vector3d(5.0, -0.4, 0.0), Eigen::Vector3d(5.5, -0.5, 0.02),
        Eigen::Vector3d(6.0, -0.45, -0.02), Eigen::Vector3d(5.2, -0.6, 0.01)})
    used.push_back(ModelPose(T, c));
  Mat6 info = Mat6::Zero();
  for (const PosePair& p : used) info += Information(T, p);
  const Mat6 cov = info.inverse();
  const auto hint = SuggestNextPose(used, T, cov, k);
  ASSERT_TRUE(hint.has_value());
  EXPECT_NEAR(hint->sigma_now, WorstTranslationSigma(cov), 1e-12);
  EXPECT_LT(hint->sigma_after, hint->sigma_now);
  // A fifth pose repeating the first shrinks the worst axis less than the suggested one.
  const double repeat = WorstTranslationSigma(Mat6(info + Information(T, used[0])).inverse());
  EXPECT_LT(hint->sigma_after, repeat);
  // The suggestion is a placement the camera sees whole, and as stated.
  const Eigen::Vector3d c = hint->centre;
  EXPECT_NEAR(c.norm(), hint->distance, 1e-9);
  EXPECT_NEAR(std::atan2(c.y(), c.x()), hint->bearing, 1e-9);
  const Eigen::Vector2d q = ProjectPoint(k, T * c);
  EXPECT_GT(q.x(), 0);
  EXPECT_LT(q.x(), 640);
  EXPECT_GT(q.y(), 0);
  EXPECT_LT(q.y(), 480);
}

TEST(NextPose, NoHintWithoutTheDetectionsCovariances) {
  const Rigid3 T = sim::SimulationOptions::Paper().T_camera_lidar;
  std::vector<PosePair> used;
  for (double x : {4.0, 5.0, 6.0})
    used.push_back(CirclePair(
        "p", {{x, 0.1 * x, 0}, {-1, 0, 0}, 0.25},
        {T * Eigen::Vector3d(x, 0.1 * x, 0), T.rotation() * Eigen::Vector3d(-1, 0, 0), 0.25}));
  EXPECT_FALSE(SuggestNextPose(used, T, TranslationOnly(0.003), Pinhole()).has_value());
}

}  // namespace
}  // namespace ringcal::extrinsic
