// The detectors on data that reads well but is no pose at all: empty, tiny, blank, noisy or
// degenerate images and scans. Each must come back unusable with a verdict in words, never throw
// or crash: these are what a wrong folder, a covered lens or a lidar that saw nothing give.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "camera/camera_detector.h"
#include "lidar/lidar_detector.h"

namespace ringcal {
namespace {

Intrinsics Camera640() {
  Intrinsics k;
  k.fx = 820;
  k.fy = 805;
  k.cx = 320;
  k.cy = 240;
  k.image_width = 640;
  k.image_height = 480;
  return k;
}

void ExpectImageRefused(const cv::Mat& image, const std::string& what) {
  SCOPED_TRACE(what);
  const Intrinsics k = Camera640();
  CameraDetection d;
  ASSERT_NO_THROW(d = DetectCameraTarget(image, k, TargetSpec{}));
  EXPECT_FALSE(d.usable);
  EXPECT_FALSE(d.verdict.empty());
  EXPECT_NE(d.verdict, "ok");
  // Measured without intrinsics, as when they are to be estimated from the rings.
  ASSERT_NO_THROW(d = MeasureCameraRing(image, nullptr, TargetSpec{}));
  EXPECT_FALSE(d.ring_measured);
  EXPECT_FALSE(d.verdict.empty());
}

TEST(OddData, CameraDetectorRefusesImagesWithoutOneWholeRing) {
  ExpectImageRefused(cv::Mat(), "no pixels");
  ExpectImageRefused(cv::Mat(1, 1, CV_8UC1, cv::Scalar(128)), "1 x 1");
  ExpectImageRefused(cv::Mat(3, 5, CV_8UC1, cv::Scalar(0)), "3 x 5");
  ExpectImageRefused(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), "black (lens cap)");
  ExpectImageRefused(cv::Mat(480, 640, CV_8UC1, cv::Scalar(255)), "white (overexposed)");
  cv::Mat noise(480, 640, CV_8UC1);
  cv::randu(noise, 0, 256);
  ExpectImageRefused(noise, "uniform noise");
  cv::Mat squares(480, 640, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < 480; y += 40)
    for (int x = (y / 40) % 2 * 40; x < 640; x += 80)
      cv::rectangle(squares, cv::Rect(x, y, 40, 40), cv::Scalar(0), cv::FILLED);
  ExpectImageRefused(squares, "a chessboard");
  // A ring cut by the image's edge, and one a few pixels across.
  cv::Mat cut(480, 640, CV_8UC1, cv::Scalar(200));
  cv::circle(cut, {630, 240}, 90, cv::Scalar(20), cv::FILLED);
  cv::circle(cut, {630, 240}, 60, cv::Scalar(90), cv::FILLED);
  ExpectImageRefused(cut, "a ring cut by the edge");
  cv::Mat tiny(480, 640, CV_8UC1, cv::Scalar(200));
  cv::circle(tiny, {320, 240}, 3, cv::Scalar(20), cv::FILLED);
  cv::circle(tiny, {320, 240}, 1, cv::Scalar(90), cv::FILLED);
  ExpectImageRefused(tiny, "a ring 6 px across");
}

TEST(OddData, ABullsEyeIsRefusedForItsRadiiOnceTheIntrinsicsAreKnown) {
  // Dark rings inside light ones, 20 px each: the one from 60 to 80 px has a hole in about the
  // target's ratio of radii (0.75 against 0.70) and is found; on the plane its outer edge gives,
  // its inner edge measures 7 % too large.
  cv::Mat bullseye(480, 640, CV_8UC1, cv::Scalar(230));
  for (int r = 200, k = 0; r > 10; r -= 20, ++k)
    cv::circle(bullseye, {320, 240}, r, cv::Scalar(k % 2 ? 230 : 15), cv::FILLED);
  CameraDetection d;
  ASSERT_NO_THROW(d = DetectCameraTarget(bullseye, Camera640(), TargetSpec{}));
  EXPECT_TRUE(d.ring_measured);
  EXPECT_FALSE(d.usable);
  EXPECT_NE(d.verdict.find("radii misfit"), std::string::npos) << d.verdict;
  EXPECT_NEAR(d.inner_radius_measured / TargetSpec{}.outer_radius, 0.75, 0.02);
  // Without intrinsics the ring is measured; its ratio is judged once they are estimated.
  ASSERT_NO_THROW(d = MeasureCameraRing(bullseye, nullptr, TargetSpec{}));
  EXPECT_TRUE(d.ring_measured) << d.verdict;
}

Scan Points(const std::vector<Eigen::Vector3f>& xyz, int layer = -1) {
  Scan s;
  for (const auto& p : xyz) s.points.push_back({p.x(), p.y(), p.z(), 10.0f, layer});
  s.has_layer = layer >= 0;
  s.has_intensity = true;
  return s;
}

void ExpectScansRefused(const std::vector<Scan>& scans, const std::string& what) {
  SCOPED_TRACE(what);
  lidar::LidarDetection d;
  ASSERT_NO_THROW(d = lidar::DetectLidarTarget(scans, TargetSpec{}));
  EXPECT_FALSE(d.usable);
  EXPECT_FALSE(d.verdict.empty());
  EXPECT_NE(d.verdict, "ok");
}

TEST(OddData, LidarDetectorRefusesScansWithoutTheBoardAndItsHole) {
  ExpectScansRefused({}, "no scan");
  ExpectScansRefused({Scan{}}, "a scan without points");
  ExpectScansRefused({Points({{5, 0, 0}})}, "one point");
  ExpectScansRefused({Points({{5, 0, 0}, {5, 0, 0}, {5, 0, 0}, {5, 0, 0}})},
                     "one point four times");
  std::vector<Eigen::Vector3f> line, far, cube, plate;
  for (int i = 0; i < 1000; ++i) line.emplace_back(5, -1 + 0.002f * i, 0);
  ExpectScansRefused({Points(line, 0)}, "points on a line");
  for (int i = 0; i < 1000; ++i) far.emplace_back(1e30f, 1e29f * static_cast<float>(i), 0);
  ExpectScansRefused({Points(far, 1)}, "points at 1e30 m");
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-3, 3);
  for (int i = 0; i < 5000; ++i) cube.emplace_back(5 + u(rng), u(rng), u(rng));
  ExpectScansRefused({Points(cube)}, "a cloud of noise");
  // A plate without a hole, in four layers.
  std::vector<Scan> layers;
  for (int l = 0; l < 4; ++l) {
    plate.clear();
    for (int i = 0; i < 400; ++i) plate.emplace_back(5, -0.5f + 0.0025f * i, -0.3f + 0.2f * l);
    layers.push_back(Points(plate, l));
  }
  ExpectScansRefused(layers, "a board without a hole");
}

}  // namespace
}  // namespace ringcal
