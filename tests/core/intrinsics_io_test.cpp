#include "io/intrinsics_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core/persistence.hpp>

#include "test_util.h"

namespace ringcal {
namespace {

Intrinsics Sample() {
  return *test::SampleResult().intrinsics;
}

TEST(IntrinsicsIo, OpenCvWriteReadRoundTrip) {
  test::TempDir dir;
  ASSERT_TRUE(WriteIntrinsicsOpenCv(Sample(), dir / "camera.yaml").ok());
  auto k = ReadIntrinsics(dir / "camera.yaml");
  ASSERT_TRUE(k.ok()) << k.message();
  EXPECT_EQ(k->fx, 712.5);
  EXPECT_EQ(k->fy, 698.25);
  EXPECT_EQ(k->cx, 319.5);
  EXPECT_EQ(k->cy, 241.125);
  EXPECT_EQ(k->distortion, Sample().distortion);
  EXPECT_EQ(k->image_width, 640);
  EXPECT_EQ(k->image_height, 480);
}

TEST(IntrinsicsIo, WrittenFileIsReadableByCvFileStorage) {
  test::TempDir dir;
  ASSERT_TRUE(WriteIntrinsicsOpenCv(Sample(), dir / "camera.yaml").ok());
  cv::FileStorage fs((dir / "camera.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat k, d;
  fs["camera_matrix"] >> k;
  fs["distortion_coefficients"] >> d;
  EXPECT_EQ(k.at<double>(0, 0), 712.5);
  EXPECT_EQ(k.at<double>(1, 2), 241.125);
  EXPECT_EQ(d.total(), 5u);
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
}

TEST(IntrinsicsIo, ReadsOpenCvsOwnCalibrationOutput) {
  const std::filesystem::path real = "/usr/share/doc/opencv-doc/examples/data/left_intrinsics.yml";
  if (!std::filesystem::exists(real)) GTEST_SKIP() << "opencv-doc is not installed";
  auto k = ReadIntrinsics(real);
  ASSERT_TRUE(k.ok()) << k.message();
  EXPECT_NEAR(k->fx, 535.91573396163199, 1e-9);
  EXPECT_NEAR(k->cy, 235.57082909788173, 1e-9);
  EXPECT_EQ(k->distortion.size(), 5u);
  EXPECT_EQ(k->image_width, 640);
}

TEST(IntrinsicsIo, ReadsRosCameraInfo) {
  test::TempDir dir;
  test::WriteText(dir / "ost.yaml", test::kRosCameraInfo);
  auto k = ReadIntrinsics(dir / "ost.yaml");
  ASSERT_TRUE(k.ok()) << k.message();
  EXPECT_EQ(k->fx, 700.5);
  EXPECT_EQ(k->fy, 690.75);
  EXPECT_EQ(k->cx, 320.25);
  EXPECT_EQ(k->cy, 240.5);
  EXPECT_EQ(k->distortion.size(), 5u);
  EXPECT_EQ(k->distortion[0], -0.2);
  EXPECT_EQ(k->image_height, 480);
}

}  // namespace
}  // namespace ringcal
