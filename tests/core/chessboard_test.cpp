// Intrinsics from OpenCV's own chessboard photos, against OpenCV's own result for them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>

#include "camera/chessboard.h"
#include "camera/projection.h"
#include "common/status.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

TEST(Chessboard, RealPhotosGiveOpenCvsIntrinsicsWithinOnePercent) {
  const fs::path data = "/usr/share/doc/opencv-doc/examples/data";
  ASSERT_TRUE(fs::exists(data / "left_intrinsics.yml"))
      << "opencv-doc is not installed (packaging/install-deps.sh)";
  std::vector<fs::path> images;
  for (int i = 1; i <= 14; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "left%02d.jpg", i);
    if (fs::exists(data / name)) images.push_back(data / name);
  }
  ASSERT_GE(images.size(), 10u);
  ChessboardOptions o;  // 9x6 inner corners, 25 mm squares
  auto calib = CalibrateFromChessboards(images, o);
  ASSERT_TRUE(calib.ok()) << calib.message();
  auto reference = ReadIntrinsics(data / "left_intrinsics.yml");
  ASSERT_TRUE(reference.ok()) << reference.message();
  const Intrinsics& k = calib->intrinsics;
  const Intrinsics& r = *reference;
  EXPECT_NEAR(k.fx / r.fx, 1.0, 0.01);
  EXPECT_NEAR(k.fy / r.fy, 1.0, 0.01);
  EXPECT_NEAR(k.cx / r.cx, 1.0, 0.01);
  EXPECT_NEAR(k.cy / r.cy, 1.0, 0.01);
  EXPECT_LT(calib->rms_px, 1.0);
  EXPECT_EQ(k.image_width, 640);
}

// A chessboard of 9 x 6 inner corners (25 mm squares, a white margin of one square) seen through
// `lens` from T_camera_board, 3 x 3 rays a pixel.
cv::Mat RenderChessboard(const Intrinsics& lens, const Eigen::Isometry3d& T_camera_board) {
  cv::Mat image(lens.image_height, lens.image_width, CV_8UC1);
  const Eigen::Isometry3d T_board_camera = T_camera_board.inverse();
  std::vector<Eigen::Vector2d> px;
  for (int v = 0; v < image.rows; ++v) {
    px.clear();
    for (int u = 0; u < image.cols; ++u)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) px.emplace_back(u + (j - 1) / 3.0, v + (i - 1) / 3.0);
    const std::vector<Eigen::Vector3d> rays = PixelRays(lens, px);
    for (int u = 0; u < image.cols; ++u) {
      double sum = 0;
      for (int s = 0; s < 9; ++s) {
        const Eigen::Vector3d dir = T_board_camera.linear() * rays[static_cast<size_t>(9 * u + s)];
        const Eigen::Vector3d o = T_board_camera.translation();
        double value = 60;  // the room behind
        if (dir.z() * o.z() < 0) {
          const Eigen::Vector3d hit = o - o.z() / dir.z() * dir;
          // 10 x 7 squares, the margin around them; inner corner (c, r) at (c, r) * square.
          const double x = hit.x() / 0.025 + 1, y = hit.y() / 0.025 + 1;
          if (x >= -1 && x < 11 && y >= -1 && y < 8) {
            const bool inside = x >= 0 && x < 10 && y >= 0 && y < 7;
            value = inside && ((static_cast<int>(x) + static_cast<int>(y)) % 2 == 0) ? 20 : 235;
          }
        }
        sum += value;
      }
      image.at<uint8_t>(v, u) = static_cast<uint8_t>(std::lround(sum / 9));
    }
  }
  return image;
}

TEST(Chessboard, AFisheyeLensIsCalibratedThroughCvFisheye) {
  Intrinsics truth;
  truth.lens = LensModel::kFisheye;
  truth.fx = 300;
  truth.fy = 299;
  truth.cx = 322.5;
  truth.cy = 236.0;
  truth.distortion = {-0.04, -0.01, 0.01, -0.005};
  truth.image_width = 640;
  truth.image_height = 480;
  test::TempDir dir;
  std::vector<fs::path> images;
  int n = 0;
  // The board 0.35-0.5 m away, turned about both axes, across the field (to 40 deg off the axis).
  for (double yaw : {-40.0, -15.0, 15.0, 40.0})
    for (double pitch : {-25.0, 25.0}) {
      const Eigen::Vector3d centre(std::sin(yaw * M_PI / 180) * 0.3,
                                   std::sin(pitch * M_PI / 180) * 0.25, 0.35 + 0.02 * n);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = (Eigen::AngleAxisd(-0.6 * yaw * M_PI / 180, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(0.6 * pitch * M_PI / 180, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
      T.translation() = centre - T.linear() * Eigen::Vector3d(0.1, 0.0625, 0);  // board centred
      images.push_back(dir / ("board" + std::to_string(n++) + ".png"));
      ASSERT_TRUE(WriteImage(images.back(), RenderChessboard(truth, T)).ok());
    }
  ChessboardOptions o;
  o.lens = LensModel::kFisheye;
  auto calib = CalibrateFromChessboards(images, o);
  ASSERT_TRUE(calib.ok()) << calib.message();
  const Intrinsics& k = calib->intrinsics;
  EXPECT_GE(calib->used.size(), 6u);
  EXPECT_EQ(k.lens, LensModel::kFisheye);
  ASSERT_EQ(k.distortion.size(), 4u);
  EXPECT_NEAR(k.fx / truth.fx, 1.0, 0.01);
  EXPECT_NEAR(k.fy / truth.fy, 1.0, 0.01);
  EXPECT_NEAR(k.cx, truth.cx, 2.0);
  EXPECT_NEAR(k.cy, truth.cy, 2.0);
  // The lens as a whole, where the boards were: a ray 35 deg off the axis lands where the true
  // lens puts it.
  const Eigen::Vector3d ray(std::sin(35 * M_PI / 180), 0.1, std::cos(35 * M_PI / 180));
  EXPECT_LT((ProjectPoint(k, ray) - ProjectPoint(truth, ray)).norm(), 1.5);
  EXPECT_LT(calib->rms_px, 0.3);
  o.fix_aspect_ratio = true;
  EXPECT_FALSE(CalibrateFromChessboards(images, o).ok());
}

TEST(Chessboard, TooFewBoardsIsAnErrorNamingTheCount) {
  ChessboardOptions o;
  auto none = CalibrateFromChessboards({}, o);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.code(), StatusCode::kTooFew) << none.message();
  EXPECT_NE(none.message().find("found in 0 images"), std::string::npos) << none.message();
  o.columns = 1;
  EXPECT_EQ(CalibrateFromChessboards({}, o).code(), StatusCode::kBadValue);
}

}  // namespace
}  // namespace ringcal
