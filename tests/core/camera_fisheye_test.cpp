// The ring through a fisheye lens, anywhere in its field: found, measured in a pinhole view
// turned toward it, its pose back in the camera frame (full figures: ringcal_bench_camera with
// RINGCAL_BENCH_LENS=fisheye or fisheye-wide).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "camera/camera_detector.h"
#include "camera/projection.h"
#include "common/status.h"
#include "pipeline/overlay.h"
#include "pipeline/session.h"
#include "sim/camera_sim.h"
#include "sim/pose_sampler.h"
#include "sim/simulation_options.h"
#include "test_util.h"

namespace ringcal {
namespace {

constexpr double kDeg = M_PI / 180;
// Tolerances per ring at 3.5 m through the wide lens (fx 400: the ring is 40 px across); the
// benchmark's medians are 1.3 mm and 0.07 deg.
constexpr double kCentreMm = 12.0;
constexpr double kNormalDeg = 0.6;
// The edges found lie this close to the true circle's image, pixels (blur 0.6 px, noise 2 levels).
constexpr double kEdgeOnCirclePx = 0.5;

// A 190 deg equidistant fisheye on a 1280 x 800 sensor, at the lidar's origin, looking along x.
sim::SimulationOptions WideFisheye() {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.camera = sim::SimulationOptions::FisheyeCamera();
  o.camera.fx = o.camera.fy = 400;
  o.camera.distortion = {0, 0, 0, 0};
  o.render.field_of_view_deg = 190;
  o.T_camera_lidar = sim::ExtrinsicFromAngles(0, 0, 0, Eigen::Vector3d::Zero());
  return o;
}

// The distance of `px` to the true outer circle's image (sampled finely).
double DistanceToCircle(const sim::SimulationOptions& o, const Rigid3& T_camera_board, double r,
                        const Eigen::Vector2d& px) {
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i < 3600; ++i)
    circle.push_back(T_camera_board * Eigen::Vector3d(r * std::cos(i * 0.1 * kDeg),
                                                      r * std::sin(i * 0.1 * kDeg), 0));
  double best = INFINITY;
  for (const Eigen::Vector2d& q : ProjectPoints(o.camera, circle))
    best = std::min(best, (q - px).norm());
  return best;
}

TEST(FisheyeRing, MeasuredAnywhereUpToSeventyFiveDegreesOffTheAxis) {
  const sim::SimulationOptions o = WideFisheye();
  const sim::CameraRenderer renderer(o.camera, o.render);
  std::mt19937_64 rng(7);
  const TargetSpec target;
  // Bearing and height of the ring in the lidar (= camera) frame; the board turned a little.
  for (auto [az_deg, height] :
       std::vector<std::pair<double, double>>{{0, 0}, {30, 0.5}, {-60, 0}, {60, -1.2}, {75, 0}}) {
    SCOPED_TRACE("azimuth " + std::to_string(az_deg));
    const double az = az_deg * kDeg;
    sim::Scene scene;
    scene.boards.push_back(
        {sim::PlaceBoard(Eigen::Vector3d(3.5 * std::cos(az), 3.5 * std::sin(az), height), 10 * kDeg,
                         -8 * kDeg, 5 * kDeg),
         o.target});
    const Rigid3 T = o.T_camera_lidar * scene.boards[0].T_lidar_board;
    const double off_axis = std::acos(T.translation().normalized().z()) / kDeg;
    const cv::Mat image = renderer.Render(scene, o.T_camera_lidar, rng);
    const CameraDetection d = DetectCameraTarget(image, o.camera, target);
    ASSERT_TRUE(d.usable) << d.verdict << " (" << off_axis << " deg off the axis)";
    ASSERT_TRUE(d.view.has_value());
    EXPECT_LT(1000 * (d.centre - sim::BoardCentre(T)).norm(), kCentreMm);
    EXPECT_LT(std::acos(std::clamp(d.normal.dot(sim::BoardNormal(T)), -1.0, 1.0)) / kDeg,
              kNormalDeg);
    // The edge points are the image's, on the true circle's (curved, not elliptic) image; the
    // fitted ellipse drawn back through the lens follows it too.
    ASSERT_GT(d.outer_edges.size(), 200u);
    std::vector<double> off;
    for (const Eigen::Vector2d& q : d.outer_edges)
      off.push_back(DistanceToCircle(o, T, target.outer_radius, q));
    std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
    EXPECT_LT(off[off.size() / 2], kEdgeOnCirclePx);
    for (const Eigen::Vector2d& q : pipeline::EllipseInImage(d.outer, o.camera, d.view, 24))
      EXPECT_LT(DistanceToCircle(o, T, target.outer_radius, q), 2 * kEdgeOnCirclePx);
    if (az_deg == 75) {
      EXPECT_GT(off_axis, 70);
    }
  }
}

TEST(FisheyeRing, APoseFromAFisheyeRingMeasuredWithoutItsLensIsRefused) {
  sim::SimulationOptions o = WideFisheye();
  o.render.supersampling = 2;  // the pose is refused, whatever its accuracy
  o.render.edge_supersampling = 0;
  const sim::CameraRenderer renderer(o.camera, o.render);
  std::mt19937_64 rng(3);
  sim::Scene scene;
  scene.boards.push_back({sim::PlaceBoard(Eigen::Vector3d(3.5, 0, 0), 0, 0, 0), o.target});
  const cv::Mat image = renderer.Render(scene, o.T_camera_lidar, rng);
  CameraDetection d = MeasureCameraRing(image, nullptr, TargetSpec{});
  ASSERT_TRUE(d.ring_measured) << d.verdict;
  EstimateCameraPose(o.camera, TargetSpec{}, &d);
  EXPECT_FALSE(d.usable);
  EXPECT_EQ(d.code, ReasonCode::kLensMismatch) << d.verdict;
}

TEST(FisheyeRing, NoLightOutsideTheFieldOfView) {
  sim::SimulationOptions o = WideFisheye();
  o.render.field_of_view_deg = 120;
  o.render.supersampling = 1;  // one ray a pixel: light or none
  o.render.edge_supersampling = 0;
  const sim::CameraRenderer renderer(o.camera, o.render);
  sim::Scene scene;
  const cv::Mat ideal = renderer.RenderIdeal(scene, o.T_camera_lidar);
  // 60 deg off the axis is 419 px from the centre (fx 400, equidistant): dark beyond it, lit
  // inside it (by the sky or the wall).
  EXPECT_EQ(ideal.at<double>(400, static_cast<int>(643.1 + 440)), 0.0);
  EXPECT_GT(ideal.at<double>(400, static_cast<int>(643.1 + 400)), 50.0);
}

TEST(FisheyeRing, IntrinsicsFromTheTargetAreRefusedForAFisheyeNamingTheFile) {
  const auto sample = test::DataDir() / "../../resources/sample";
  const auto fisheye = test::DataDir() / "acfr-vlp16" / "camera_info.yaml";
  pipeline::SessionOptions o;
  for (IntrinsicsSource estimated : {IntrinsicsSource::kOneFocal, IntrinsicsSource::kTwoFocal}) {
    o.camera_model = estimated;
    auto refused = pipeline::Session::Open(sample, fisheye, o, nullptr);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.message().find("camera_info.yaml"), std::string::npos) << refused.message();
    EXPECT_EQ(refused.code(), StatusCode::kUnsupported) << refused.message();
  }
  o.camera_model = IntrinsicsSource::kGiven;
  auto given = pipeline::Session::Open(sample, fisheye, o, nullptr);
  ASSERT_TRUE(given.ok()) << given.message();
  EXPECT_EQ(given->intrinsics().lens, LensModel::kFisheye);
}

}  // namespace
}  // namespace ringcal
