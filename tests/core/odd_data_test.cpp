// The detectors on data that reads well but is no pose at all: empty, tiny, blank, noisy or
// degenerate images and scans. Each must come back unusable with a verdict in words, never throw
// or crash: these are what a wrong folder, a covered lens or a lidar that saw nothing give.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>

#include "camera/camera_detector.h"
#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/scan_io.h"
#include "lidar/lidar_detector.h"
#include "test_util.h"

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
  // A refusal carries a code, not only words.
  EXPECT_NE(d.code, ReasonCode::kOk);
  EXPECT_NE(d.code, ReasonCode::kUnspecified) << d.verdict;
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
  EXPECT_EQ(d.code, ReasonCode::kSizeMisfit) << d.verdict;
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
  EXPECT_NE(d.code, ReasonCode::kOk);
  EXPECT_NE(d.code, ReasonCode::kUnspecified) << d.verdict;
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

// The sample's poses, damaged the way real captures are: blocks of the image blanked or
// saturated, salt-and-pepper pixels, scans thinned, cut or sprinkled with stray returns. Each
// detection must end with a verdict (usable or not), never an exception.
TEST(OddData, DamagedSamplePosesAlwaysGetAVerdict) {
  const std::filesystem::path sample = test::DataDir() / "../../resources/sample";
  auto dataset = ReadDatasetManifest(sample);
  ASSERT_TRUE(dataset.ok()) << dataset.message();
  auto k = ReadIntrinsics(dataset->Resolve("camera.yaml"));
  ASSERT_TRUE(k.ok()) << k.message();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int usable = 0, trials = 0;
  double worst = 0;  // largest centre shift of a usable damaged pose, fraction of its distance
  for (const PoseEntry& pose : dataset->poses) {
    auto image = ReadImage(dataset->Resolve(pose.image));
    auto scan = ReadScan(dataset->Resolve(pose.scans[0]));
    ASSERT_TRUE(image.ok() && scan.ok());
    const CameraDetection clean = DetectCameraTarget(*image, *k, dataset->target);
    ASSERT_TRUE(clean.usable) << pose.id << ": " << clean.verdict;
    for (int t = 0; t < 6; ++t, ++trials) {
      cv::Mat damaged = image->clone();
      for (int b = 0; b < 3; ++b) {
        const int w = 1 + static_cast<int>(200 * u(rng)), h = 1 + static_cast<int>(200 * u(rng));
        const cv::Rect r(static_cast<int>(u(rng) * (damaged.cols - 1)),
                         static_cast<int>(u(rng) * (damaged.rows - 1)), w, h);
        damaged(r & cv::Rect(0, 0, damaged.cols, damaged.rows)) =
            cv::Scalar(u(rng) < 0.5 ? 0 : 255);
      }
      for (int i = 0; i < 2000; ++i)
        damaged.at<uint8_t>(static_cast<int>(u(rng) * damaged.rows),
                            static_cast<int>(u(rng) * damaged.cols)) = u(rng) < 0.5 ? 0 : 255;
      Scan thinned;
      thinned.has_layer = scan->has_layer;
      thinned.has_intensity = scan->has_intensity;
      const double keep = u(rng), cut = u(rng);
      for (const ScanPoint& p : scan->points)
        if (u(rng) < keep && p.y < 10 * cut) thinned.points.push_back(p);
      for (int i = 0; i < 200; ++i)
        thinned.points.push_back(
            {static_cast<float>(20 * u(rng)), static_cast<float>(20 * u(rng) - 10),
             static_cast<float>(4 * u(rng) - 2), 1.0f, static_cast<int>(4 * u(rng))});
      CameraDetection c;
      lidar::LidarDetection l;
      ASSERT_NO_THROW(c = DetectCameraTarget(damaged, *k, dataset->target)) << pose.id << " " << t;
      ASSERT_NO_THROW(l = lidar::DetectLidarTarget({thinned}, dataset->target))
          << pose.id << " " << t;
      EXPECT_FALSE(c.verdict.empty());
      EXPECT_FALSE(l.verdict.empty());
      EXPECT_EQ(c.usable, c.verdict == "ok") << c.verdict;
      EXPECT_EQ(l.usable, l.verdict == "ok") << l.verdict;
      // The code says the same as the words, and every refusal has one.
      EXPECT_EQ(c.usable, c.code == ReasonCode::kOk) << c.verdict;
      EXPECT_EQ(l.usable, l.code == ReasonCode::kOk) << l.verdict;
      EXPECT_NE(c.code, ReasonCode::kUnspecified) << c.verdict;
      EXPECT_NE(l.code, ReasonCode::kUnspecified) << l.verdict;
      usable += c.usable;
      // What is still called usable is still right: the damage left the ring's edges alone.
      if (c.usable) {
        worst = std::max(worst, (c.centre - clean.centre).norm() / clean.centre.norm());
        EXPECT_LT((c.centre - clean.centre).norm(), 0.01 * clean.centre.norm())
            << pose.id << " " << t;
      }
    }
  }
  std::printf(
      "damaged sample poses: the camera still finds the ring in %d of %d, its centre at "
      "most %.3f %% of the distance from the undamaged pose's\n",
      usable, trials, 100 * worst);
}

// A bright block across the left of the sample's first ring (its outer edge hidden there, the
// block's straight side against the black ring instead): the edge points along that side must not
// pull the outer ellipse. Before the second, tighter inlier pass the centre moved 0.29 % of the
// distance (16 mm at 5.7 m) with an "ok"; over 640 randomly damaged sample poses, up to 0.9 %.
TEST(OddData, ABrightBlockAcrossTheRingDoesNotPullItsEllipse) {
  const std::filesystem::path sample = test::DataDir() / "../../resources/sample";
  auto dataset = ReadDatasetManifest(sample);
  ASSERT_TRUE(dataset.ok()) << dataset.message();
  auto k = ReadIntrinsics(dataset->Resolve("camera.yaml"));
  auto image = ReadImage(dataset->Resolve(dataset->poses[0].image));
  ASSERT_TRUE(k.ok() && image.ok());
  const CameraDetection clean = DetectCameraTarget(*image, *k, dataset->target);
  ASSERT_TRUE(clean.usable) << clean.verdict;
  for (double reach : {0.9, 0.8, 0.7}) {  // the block's edge, in outer semi-axes left of centre
    cv::Mat blocked = image->clone();
    const int right = static_cast<int>(clean.outer.centre.x() - reach * clean.outer.a);
    cv::rectangle(blocked, cv::Rect(cv::Point(0, 0), cv::Point(right, blocked.rows - 1)),
                  cv::Scalar(255), cv::FILLED);
    const CameraDetection d = DetectCameraTarget(blocked, *k, dataset->target);
    if (d.usable) {
      const double shift = (d.centre - clean.centre).norm() / clean.centre.norm();
      std::printf("a bright block to %.1f a left of the centre: the centre moved %.3f %%\n", reach,
                  100 * shift);
      EXPECT_LT(shift, 0.001) << reach;
    } else {  // at 0.7 the block reaches the hole: no ring is left to find
      std::printf("a bright block to %.1f a left of the centre: %s\n", reach, d.verdict.c_str());
      EXPECT_FALSE(d.verdict.empty());
    }
  }
}

}  // namespace
}  // namespace ringcal
