#include "io/image_io.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "test_util.h"

namespace ringcal {
namespace {

TEST(ImageIo, WritesAndReadsPngLosslessly) {
  test::TempDir dir;
  cv::Mat img(48, 64, CV_8UC1, cv::Scalar(200));
  cv::circle(img, {32, 24}, 10, cv::Scalar(10), -1);
  ASSERT_TRUE(WriteImage(dir / "i.png", img).ok());
  auto back = ReadImage(dir / "i.png");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(cv::norm(img, *back, cv::NORM_INF), 0.0);
  auto color = ReadImage(dir / "i.png", ImageColor::kColor);
  ASSERT_TRUE(color.ok());
  EXPECT_EQ(color->channels(), 3);
}

TEST(ImageIo, ReadsJpeg) {
  test::TempDir dir;
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(20, 120, 220));
  ASSERT_TRUE(WriteImage(dir / "i.jpg", img).ok());
  auto back = ReadImage(dir / "i.jpg", ImageColor::kColor);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->size(), img.size());
  EXPECT_LT(cv::norm(img, *back, cv::NORM_INF), 8.0);
}

}  // namespace
}  // namespace ringcal
