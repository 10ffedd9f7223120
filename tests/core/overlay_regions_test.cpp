// The regions of interest drawn over a pose's overlay (the overlay command, the Overlay tab and
// the HTML report): the image rectangle as a frame just outside it, the lidar box's edges where
// they are in front of the camera.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "pipeline/overlay.h"

namespace ringcal {
namespace {

Intrinsics Camera() {
  Intrinsics k;
  k.fx = k.fy = 500;
  k.cx = 319.5;
  k.cy = 239.5;
  k.image_width = 640;
  k.image_height = 480;
  return k;
}

// Lidar x forward, y left, z up; camera z forward, x right, y down; the lidar 0.1 m above it.
Rigid3 CameraFromLidar() {
  Eigen::Matrix3d r;
  r << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return Rigid3(r, Eigen::Vector3d(0, -0.1, 0));
}

bool Violet(const cv::Mat& picture, int x, int y) {
  const cv::Vec3b c = picture.at<cv::Vec3b>(y, x);
  return c[0] > 150 && c[2] > 100 && c[1] < 130;  // BGR
}

int ChangedPixels(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(diff);
}

TEST(OverlayRegions, TheImageRegionIsFramedJustOutsideItsPixels) {
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::Mat picture = grey.clone();
  pipeline::DrawRegions(picture, ImageRoi{100, 80, 200, 150}, std::nullopt, Rigid3(), Camera());
  // The first dash of each edge starts at a corner, one pixel outside the rectangle.
  EXPECT_TRUE(Violet(picture, 102, 79));   // top edge
  EXPECT_TRUE(Violet(picture, 99, 82));    // left edge
  EXPECT_TRUE(Violet(picture, 300, 228));  // right edge, near the bottom-right corner
  EXPECT_TRUE(Violet(picture, 297, 230));  // bottom edge
  // Inside and far outside, the picture is as it was.
  for (const cv::Point p : {cv::Point(200, 155), cv::Point(104, 84), cv::Point(50, 400)})
    EXPECT_EQ(picture.at<cv::Vec3b>(p), grey.at<cv::Vec3b>(p)) << p;
  // Dashed: along the top edge some pixels are left as they were.
  int gaps = 0;
  for (int x = 100; x < 300; ++x) gaps += !Violet(picture, x, 79);
  EXPECT_GT(gaps, 40);
  EXPECT_LT(gaps, 140);

  cv::Mat untouched = grey.clone();
  pipeline::DrawRegions(untouched, std::nullopt, std::nullopt, Rigid3(), Camera());
  EXPECT_EQ(ChangedPixels(untouched, grey), 0);
}

TEST(OverlayRegions, TheLidarBoxIsDrawnWhereItIsInFrontOfTheCamera) {
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  const Intrinsics k = Camera();
  const Rigid3 T = CameraFromLidar();
  // A box around a board 5 m ahead: its near face's corners project where the pinhole says.
  const LidarBox ahead{{4.5, -0.5, -0.5}, {5.5, 0.5, 0.5}};
  cv::Mat picture = grey.clone();
  pipeline::DrawRegions(picture, std::nullopt, ahead, T, k);
  const Eigen::Vector3d corner = T * Eigen::Vector3d(4.5, 0.5, 0.5);  // near, left, top
  const int u = cvRound(k.fx * corner.x() / corner.z() + k.cx);
  const int v = cvRound(k.fy * corner.y() / corner.z() + k.cy);
  int near_corner = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) near_corner += Violet(picture, u + dx, v + dy);
  EXPECT_GT(near_corner, 0) << "corner at " << u << ", " << v;
  EXPECT_EQ(picture.at<cv::Vec3b>(240, 320), grey.at<cv::Vec3b>(240, 320));  // the box's middle
  const int drawn = ChangedPixels(picture, grey);
  EXPECT_GT(drawn, 400);  // twelve edges, about 110 px for each face's side

  // Behind the lidar (hence the camera): nothing is drawn, and nothing breaks.
  cv::Mat behind = grey.clone();
  pipeline::DrawRegions(behind, std::nullopt, LidarBox{{-5.5, -0.5, -0.5}, {-4.5, 0.5, 0.5}}, T, k);
  EXPECT_EQ(ChangedPixels(behind, grey), 0);
  // Around the rig: only the parts in front of the camera are drawn.
  cv::Mat around = grey.clone();
  pipeline::DrawRegions(around, std::nullopt, LidarBox{{-5, -2, -1}, {5, 2, 1}}, T, k);
  EXPECT_GT(ChangedPixels(around, grey), 0);
}

}  // namespace
}  // namespace ringcal
