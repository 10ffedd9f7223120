// What a pose's overlay draws (the overlay command, the Overlay tab and the HTML report): the
// regions of interest (the image rectangle as a frame just outside it, the lidar box's edges where
// the camera sees them), and no lidar point or circle the camera cannot see, even through a lens
// model that folds far-off points back into the picture.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "camera/projection.h"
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

// A barrel lens given by k1 alone, as `ringcal simulate --distortion=-0.25,0,0,0` makes: its model
// r (1 + k1 r^2) stops growing at r = 1.15 (49 deg off the axis) and sends r = 2.1 (64.5 deg)
// back inside the image, on the other side of the centre.
Intrinsics FoldingLens() {
  Intrinsics k = Camera();
  k.distortion = {-0.25, 0, 0, 0, 0};
  return k;
}

TEST(Overlay, ThePictureShowsOnlyWhatTheLensSees) {
  const Intrinsics k = FoldingLens();
  // The folded point would land about 107 px left of the centre.
  ASSERT_LT(std::abs(ProjectPoint(k, {2.1, 0, 1}).x() - 212.0), 2.0);

  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  Scan scan;
  ScanPoint far_right;  // T = identity below: lidar frame = camera frame
  far_right.x = 2.1f;
  far_right.z = 1.0f;
  ScanPoint ahead;
  ahead.x = 0.1f;
  ahead.z = 2.0f;
  scan.points = {far_right};
  pipeline::OverlayOptions options;
  options.opacity = 1;
  options.legend = false;  // the dots alone (the next test has the key)
  const cv::Mat none = pipeline::DrawOverlay(grey, {scan}, Rigid3(), k, nullptr, 0.23, options);
  EXPECT_EQ(ChangedPixels(none, grey), 0);
  scan.points = {far_right, ahead};
  const cv::Mat one = pipeline::DrawOverlay(grey, {scan}, Rigid3(), k, nullptr, 0.23, options);
  const Eigen::Vector2d px = ProjectPoint(k, {0.1, 0, 2});
  EXPECT_NE(one.at<cv::Vec3b>(cvRound(px.y()), cvRound(px.x())), grey.at<cv::Vec3b>(0, 0));
  EXPECT_EQ(one.at<cv::Vec3b>(240, 212), grey.at<cv::Vec3b>(0, 0));
  EXPECT_LT(ChangedPixels(one, grey), 30);  // one dot of radius 2
}

// Issue 22's basics: the range colours' key, at the bottom left, with both ends of the scale;
// none when no point is in view (nothing to key).
TEST(Overlay, TheRangeColoursHaveAKey) {
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  Scan scan;
  for (float z : {3.0f, 5.0f, 8.0f}) {
    ScanPoint p;
    p.z = z;
    scan.points.push_back(p);
  }
  pipeline::OverlayOptions options;
  options.min_range = 3;
  options.max_range = 8;
  const cv::Mat keyed =
      pipeline::DrawOverlay(grey, {scan}, Rigid3(), Camera(), nullptr, 0.23, options);
  const cv::Mat corner = keyed(cv::Rect(0, 440, 260, 40));
  // Turbo's ends: a dark blue (blue channel above red) and a dark red (red above blue).
  bool blue = false, red = false;
  for (int y = 0; y < corner.rows; ++y)
    for (int x = 0; x < corner.cols; ++x) {
      const cv::Vec3b c = corner.at<cv::Vec3b>(y, x);
      blue |= c[0] > 120 && c[2] < 90;
      red |= c[2] > 120 && c[0] < 60;
    }
  EXPECT_TRUE(blue && red);
  options.legend = false;
  const cv::Mat plain =
      pipeline::DrawOverlay(grey, {scan}, Rigid3(), Camera(), nullptr, 0.23, options);
  EXPECT_GT(ChangedPixels(keyed, plain), 500);
  EXPECT_EQ(ChangedPixels(plain(cv::Rect(0, 440, 260, 40)), grey(cv::Rect(0, 440, 260, 40))), 0);
  options.legend = true;
  const cv::Mat empty = pipeline::DrawOverlay(grey, {}, Rigid3(), Camera(), nullptr, 0.23, options);
  EXPECT_EQ(ChangedPixels(empty, grey), 0);
}

TEST(Overlay, ALidarCircleBehindTheCameraIsNotDrawn) {
  pipeline::PoseState pose = pipeline::PoseState::Named("p01");
  pose.lidar.usable = true;
  pose.lidar.centre = {0, 0.2, 5};  // T = identity: lidar frame = camera frame
  pose.lidar.normal = {0, 0, -1};
  const auto ahead = pipeline::LidarCircleInImage(pose.lidar, Rigid3(), Camera(), 0.23);
  ASSERT_EQ(ahead.size(), 120u);
  EXPECT_NEAR(ahead[0].y() - 239.5, 500 * 0.2 / 5, 500 * 0.23 / 5 + 1e-9);

  // The same circle 5 m behind: it would project, mirrored, over the image's middle.
  pose.lidar.centre = {0, 0.2, -5};
  EXPECT_TRUE(pipeline::LidarCircleInImage(pose.lidar, Rigid3(), Camera(), 0.23).empty());
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  const cv::Mat picture = pipeline::DrawOverlay(grey, {}, Rigid3(), Camera(), &pose, 0.23);
  EXPECT_EQ(ChangedPixels(picture, grey), 0);
}

TEST(OverlayRegions, ABoxAllAroundTheViewDrawsNothingThroughTheLens) {
  // The camera looks out through the box's far face, 100 m ahead and 100 m to every side: no
  // edge is in view (without the view check, this lens drew an X across the whole image).
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::Mat picture = grey.clone();
  pipeline::DrawRegions(picture, std::nullopt, LidarBox{{0.5, -100, -100}, {100, 100, 100}},
                        CameraFromLidar(), FoldingLens());
  EXPECT_EQ(ChangedPixels(picture, grey), 0);
  // A room-sized box (lidar.roi's example in docs/formats.md): its far face is in view.
  pipeline::DrawRegions(picture, std::nullopt, LidarBox{{0, -10, -2}, {30, 10, 3}},
                        CameraFromLidar(), FoldingLens());
  EXPECT_GT(ChangedPixels(picture, grey), 500);
}

}  // namespace
}  // namespace ringcal

namespace ringcal {
namespace {

TEST(Overlay, ABoardOutlineIsDrawnWhereItsCornersProjectAndNotFromBehind) {
  const Intrinsics k = Camera();
  // A 0.6 x 0.8 m board 2 m ahead: its corners at (319.5 -+ 75, 239.5 -+ 100) px.
  const std::array<Eigen::Vector3d, 4> board = {
      Eigen::Vector3d(-0.3, -0.4, 2), Eigen::Vector3d(0.3, -0.4, 2), Eigen::Vector3d(0.3, 0.4, 2),
      Eigen::Vector3d(-0.3, 0.4, 2)};
  const std::vector<Eigen::Vector2d> outline = pipeline::OutlineInImage(board, k, 8);
  ASSERT_EQ(outline.size(), 32u);
  EXPECT_LT((outline[0] - Eigen::Vector2d(244.5, 139.5)).norm(), 1e-9);
  EXPECT_LT((outline[8] - Eigen::Vector2d(394.5, 139.5)).norm(), 1e-9);
  EXPECT_LT((outline[4] - Eigen::Vector2d(319.5, 139.5)).norm(), 1e-9);  // halfway along a side
  std::array<Eigen::Vector3d, 4> behind = board;
  behind[2].z() = -1;  // a corner behind the camera: no outline a closed line could show
  EXPECT_TRUE(pipeline::OutlineInImage(behind, k).empty());
}

}  // namespace
}  // namespace ringcal
