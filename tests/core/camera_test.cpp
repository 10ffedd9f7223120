// The camera side with given intrinsics, against the simulator's truth (full figures:
// bench/camera_accuracy.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "camera/camera_detector.h"
#include "camera/circle_pose.h"
#include "camera/ellipse_fit.h"
#include "camera/projection.h"
#include "geometry/rotation.h"
#include "sim/camera_sim.h"
#include "sim/pose_sampler.h"
#include "test_util.h"

namespace ringcal {
namespace {

// Tolerances on this small set (3 seeds x 8 poses), given intrinsics, default image noise.
constexpr double kCentreMedianMm = 3.0;
constexpr double kCentreP95Mm = 10.0;
constexpr double kNormalMedianDeg = 0.3;

using test::Percentile;

std::vector<Eigen::Vector3d> Circle(const Rigid3& T_camera_board, double r, int n = 72) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    pts.push_back(T_camera_board * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
  }
  return pts;
}

TEST(CirclePose, ClosedFormFromAnExactConicRecoversTheCircle) {
  const Rigid3 T(MatrixFromRollPitchYaw(0.3, -0.4, 0.2) * RotationX(M_PI),
                 Eigen::Vector3d(0.4, -0.2, 5));
  Intrinsics k;
  k.fx = k.fy = 1.0;  // normalised coordinates
  std::vector<Eigen::Vector2d> img;
  for (const auto& p : Circle(T, 0.33)) img.push_back(ProjectPoint(k, p));
  auto e = FitEllipseAlgebraic(img);
  ASSERT_TRUE(e.has_value());
  const auto poses = CirclePosesFromConic(e->Conic(), 0.33);
  ASSERT_EQ(poses.size(), 2u);
  Eigen::Vector3d n = T.rotation() * Eigen::Vector3d::UnitZ();
  if (n.dot(T.translation()) > 0) n = -n;
  double best_c = INFINITY, best_n = INFINITY;
  for (const CirclePose& p : poses) {
    best_c = std::min(best_c, (p.centre - T.translation()).norm());
    best_n = std::min(best_n, (p.normal - n).norm());
  }
  EXPECT_LT(best_c, 1e-4);
  EXPECT_LT(best_n, 1e-4);
}

TEST(EllipseFit, GeometricFitRecoversANoisyPartialEllipseAtLeastAsWellAsTheAlgebraicOne) {
  Ellipse truth;
  truth.centre = {320, 240};
  truth.a = 60;
  truth.b = 35;
  truth.angle = 0.4;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 1.0);
  double geo = 0, alg = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 120; ++i) {
      const double phi = 0.2 + 4.0 * i / 120;  // a 230 deg arc
      pts.push_back(truth.PointAt(phi) + Eigen::Vector2d(noise(rng), noise(rng)));
    }
    auto a = FitEllipseAlgebraic(pts);
    auto g = FitEllipseGeometric(pts);
    ASSERT_TRUE(a && g);
    alg += (a->centre - truth.centre).norm() + std::abs(a->a - truth.a) + std::abs(a->b - truth.b);
    geo += (g->centre - truth.centre).norm() + std::abs(g->a - truth.a) + std::abs(g->b - truth.b);
  }
  EXPECT_LT(geo, alg);
  EXPECT_LT(geo / 20, 2.0);  // px, summed centre and axes errors per trial
}

TEST(CameraDetection, RecoversTheRingPoseWithGivenIntrinsics) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  const sim::CameraRenderer renderer(o.camera, o.render);
  std::vector<double> centre_mm, normal_deg;
  for (int seed = 1; seed <= 3; ++seed) {
    o.seed = static_cast<uint64_t>(seed);
    std::mt19937_64 rng(o.seed);
    auto poses = sim::SamplePoses(o, rng);
    ASSERT_TRUE(poses.ok());
    for (const auto& pose : *poses) {
      const cv::Mat image = renderer.Render(pose.scene, o.T_camera_lidar, rng);
      const CameraDetection d = DetectCameraTarget(image, o.camera, TargetSpec{});
      ASSERT_TRUE(d.usable) << "seed " << seed << " " << pose.id << ": " << d.verdict;
      const Rigid3 T = o.T_camera_lidar * pose.scene.boards[0].T_lidar_board;
      centre_mm.push_back(1000 * (d.centre - sim::BoardCentre(T)).norm());
      normal_deg.push_back(std::acos(std::clamp(d.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) *
                           180 / M_PI);
      EXPECT_GT(d.outer_edges.size(), 200u);
    }
  }
  EXPECT_LE(Percentile(centre_mm, 0.5), kCentreMedianMm);
  EXPECT_LE(Percentile(centre_mm, 0.95), kCentreP95Mm);
  EXPECT_LE(Percentile(normal_deg, 0.5), kNormalMedianDeg);
}

TEST(CameraDetection, AManifestWithAWrongRadiusIsToldByTheInnerEdge) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  const sim::CameraRenderer renderer(o.camera, o.render);
  std::mt19937_64 rng(6);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  for (size_t i = 0; i < 3; ++i) {
    const cv::Mat image = renderer.Render((*poses)[i].scene, o.T_camera_lidar, rng);
    const TargetSpec board;  // the simulated board's radii: 0.33 and 0.23 m
    const CameraDetection right = DetectCameraTarget(image, o.camera, board);
    ASSERT_TRUE(right.usable) << right.verdict;
    EXPECT_NEAR(right.inner_radius_measured, board.inner_radius, 0.002 * board.inner_radius);
    EXPECT_GT(right.inner_radius_sigma, 0);
    // A manifest 1 cm off in the inner radius, or in the outer one (which sets the scale).
    TargetSpec inner_off = board, outer_off = board;
    inner_off.inner_radius = 0.24;
    outer_off.outer_radius = 0.32;
    for (const TargetSpec& wrong : {inner_off, outer_off}) {
      const CameraDetection d = DetectCameraTarget(image, o.camera, wrong);
      EXPECT_FALSE(d.usable);
      EXPECT_EQ(d.code, ReasonCode::kSizeMisfit) << d.verdict;
      EXPECT_NEAR(d.inner_radius_measured / wrong.outer_radius,
                  board.inner_radius / board.outer_radius, 0.002);
    }
    // Within the tolerance (1 %), and with the check off.
    TargetSpec close = board;
    close.inner_radius = 0.2323;
    EXPECT_TRUE(DetectCameraTarget(image, o.camera, close).usable);
    CameraDetectionOptions off;
    off.max_inner_radius_misfit = 0;
    EXPECT_TRUE(DetectCameraTarget(image, o.camera, inner_off, off).usable);
  }
}

TEST(CameraDetection, VerdictsForNoRingTwoRingsAndAnOccludedOrCutRing) {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  const sim::CameraRenderer renderer(o.camera, o.render);
  std::mt19937_64 rng(4);
  auto poses = sim::SamplePoses(o, rng);
  ASSERT_TRUE(poses.ok());
  const sim::SampledPose& pose = (*poses)[0];

  sim::Scene empty;
  const CameraDetection none =
      DetectCameraTarget(renderer.Render(empty, o.T_camera_lidar, rng), o.camera, TargetSpec{});
  EXPECT_FALSE(none.usable);
  EXPECT_EQ(none.code, ReasonCode::kNoTarget) << none.verdict;

  // A second ringed board beside the first one (on whichever side stays in the image), in view.
  bool placed = false;
  for (double shift : {1.1, -1.1, 0.9, -0.9}) {
    sim::Scene two = pose.scene;
    sim::Board copy = two.boards[0];
    const Eigen::Vector3d side = copy.T_lidar_board.rotation() * Eigen::Vector3d::UnitX();
    copy.T_lidar_board =
        Rigid3(copy.T_lidar_board.rotation(), copy.T_lidar_board.translation() + shift * side);
    if (!sim::TargetInImage(copy, o)) continue;
    two.boards.push_back(copy);
    const CameraDetection d =
        DetectCameraTarget(renderer.Render(two, o.T_camera_lidar, rng), o.camera, TargetSpec{});
    EXPECT_FALSE(d.usable);
    EXPECT_EQ(d.code, ReasonCode::kSeveralTargets) << d.verdict;
    placed = true;
    break;
  }
  EXPECT_TRUE(placed) << "no room for a second ring in the image";

  // A post hiding a third of the ring.
  cv::Mat ideal = renderer.RenderIdeal(pose.scene, o.T_camera_lidar);
  const Rigid3 T = o.T_camera_lidar * pose.scene.boards[0].T_lidar_board;
  const Eigen::Vector2d c = ProjectPoint(o.camera, T.translation());
  const double r = (ProjectPoint(o.camera, T * Eigen::Vector3d(0.33, 0, 0)) - c).norm();
  cv::rectangle(
      ideal,
      cv::Rect(cv::Point(static_cast<int>(c.x() + 0.1 * r), static_cast<int>(c.y() - 2 * r)),
               cv::Point(static_cast<int>(c.x() + 2 * r), static_cast<int>(c.y() + 2 * r))),
      cv::Scalar(70), cv::FILLED);
  const CameraDetection hidden =
      DetectCameraTarget(renderer.Finish(ideal, rng), o.camera, TargetSpec{});
  EXPECT_FALSE(hidden.usable);
  // Said as such (issue 22, defect 14: "no ring found ... ratio 0.69" sent the user to the radii).
  EXPECT_EQ(hidden.code, ReasonCode::kOccluded) << hidden.verdict;

  // Other things in front of the ring than the simulator's post: a dark disc over its edge (a
  // hand, a head), a light bar across it (a cable, a leg in a light coat).
  const cv::Mat clean = renderer.RenderIdeal(pose.scene, o.T_camera_lidar);
  const cv::Point centre(static_cast<int>(c.x()), static_cast<int>(c.y()));
  const int radius = static_cast<int>(r);
  cv::Mat hand = clean.clone(), bar = clean.clone();
  cv::circle(hand, centre + cv::Point(radius, radius / 2), radius / 2, cv::Scalar(30), cv::FILLED);
  cv::rectangle(bar, cv::Rect(centre.x - 2 * radius, centre.y + radius / 3, 4 * radius, radius / 4),
                cv::Scalar(200), cv::FILLED);
  for (const auto& [name, picture] : {std::pair{"hand", hand}, std::pair{"bar", bar}}) {
    const CameraDetection d =
        DetectCameraTarget(renderer.Finish(picture, rng), o.camera, TargetSpec{});
    EXPECT_FALSE(d.usable) << name;
    EXPECT_EQ(d.code, ReasonCode::kOccluded) << name << ": " << d.verdict;
  }
  // The image's border through the ring: the picture cut at its centre.
  const cv::Mat image = renderer.Finish(clean.clone(), rng);
  const cv::Mat cut = image(cv::Rect(centre.x, 0, image.cols - centre.x, image.rows)).clone();
  const CameraDetection off = MeasureCameraRing(cut, nullptr, TargetSpec{});
  EXPECT_FALSE(off.ring_measured);
  EXPECT_EQ(off.code, ReasonCode::kCutByBorder) << off.verdict;
}

}  // namespace
}  // namespace ringcal
