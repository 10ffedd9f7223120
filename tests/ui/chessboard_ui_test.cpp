// A chessboard dataset in the workbench, on the real ACFR recording (tests/data/acfr-vlp16; the
// data in RINGCAL_REAL_DATA, skipped where absent): the 3D view holds the board's points, its
// fitted rectangle and, once calibrated, the camera's board; the detection picture draws the
// camera's board outline, and the Image tab's toggles are named for it.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <cstdlib>
#include <filesystem>

#include "camera/projection.h"
#include "lidar_view.h"
#include "main_window.h"
#include "pose_pictures.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

TEST(ChessboardWorkbench, TheRealRecordingShowsItsBoardsInBothViews) {
  const char* env = std::getenv("RINGCAL_REAL_DATA");
  const fs::path data = fs::path(env ? env : RINGCAL_REAL_DATA) / "acfr-vlp16";
  if (!fs::exists(data / "pcd")) GTEST_SKIP() << "no real recording at " << data;
  test::TempDir dir;
  for (const char* f : {"dataset.yaml", "camera_info.yaml"})
    fs::copy(test::DataDir() / "acfr-vlp16" / f, dir / f);
  fs::copy(data / "images", dir / "images");
  fs::copy(data / "pcd", dir / "pcd");
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(dir.path().string())));
  ASSERT_TRUE(detected.wait(60000));
  // The Image tab's toggles say what a chessboard's picture draws.
  QStringList toggles;
  for (const QCheckBox* box : window.findChildren<QCheckBox*>()) toggles << box->text();
  EXPECT_TRUE(toggles.contains("Outline")) << toggles.join(", ").toStdString();
  EXPECT_TRUE(toggles.contains("Lidar")) << toggles.join(", ").toStdString();
  EXPECT_FALSE(toggles.contains("Ellipses")) << toggles.join(", ").toStdString();
  window.pose_view()->selectRow(16);  // pose17
  window.ShowView(ui::MainWindow::kLidarView);
  ui::LidarView* view = window.lidar_view();
  EXPECT_EQ(view->ActorCount("board-points"), 1);
  EXPECT_EQ(view->ActorCount("rectangle"), 1);
  EXPECT_EQ(view->ActorCount("plane"), 1);
  EXPECT_EQ(view->ActorCount("circle"), 0);  // no ring's circle for a board
  EXPECT_EQ(view->ActorCount("camera-board"), 0);
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(60000));
  ASSERT_TRUE(done[0][0].toBool());
  EXPECT_EQ(view->ActorCount("camera-board"), 1);

  // The detection picture: the camera's board outline in green, halfway along its first side.
  const pipeline::Session& s = *window.session();
  const pipeline::PoseState& pose = s.poses()[16];
  ASSERT_TRUE(pose.board_camera.usable) << pose.board_camera.verdict;
  const QImage picture =
      ui::DetectionPicture(s.dataset(), s.dataset().poses[16], pose, s.intrinsics(), std::nullopt);
  ASSERT_FALSE(picture.isNull());
  const auto& o = pose.board_camera.outline;
  const Eigen::Vector2d mid = ProjectPoints(s.intrinsics(), {(o[0] + o[1]) / 2})[0];
  int green = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const QColor c =
          picture.pixelColor(static_cast<int>(mid.x()) + dx, static_cast<int>(mid.y()) + dy);
      green += c.green() > 150 && c.red() < 150 && c.blue() < 150;
    }
  EXPECT_GT(green, 0);
}

}  // namespace
}  // namespace ringcal
