// Intrinsics from OpenCV's own chessboard photos, against OpenCV's own result for them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "camera/chessboard.h"
#include "io/intrinsics_io.h"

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

TEST(Chessboard, TooFewBoardsIsAnErrorNamingTheCount) {
  ChessboardOptions o;
  auto none = CalibrateFromChessboards({}, o);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("found in 0 images"), std::string::npos) << none.message();
  o.columns = 1;
  EXPECT_FALSE(CalibrateFromChessboards({}, o).ok());
}

}  // namespace
}  // namespace ringcal
