// Regions of interest in the workbench: the Image tab's Draw region (a rectangle dragged with the
// mouse around one of two rings in view, the pose detected again inside it, undone, kept by the
// session file and written to the manifest), and the lidar's box in the 3D view.
#include <gtest/gtest.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "io/scan_io.h"
#include "lidar_view.h"
#include "main_window.h"
#include "picture_view.h"
#include "pose_table_model.h"
#include "region_scenes.h"
#include "sim/simulator.h"
#include "test_util.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

// The camera column's verdict, whole (its tooltip).
std::string CameraVerdict(const ui::MainWindow& w, int row) {
  return w.pose_model()
      ->index(row, ui::PoseTableModel::kCamera)
      .data(Qt::ToolTipRole)
      .toString()
      .toStdString();
}

// Drags a rectangle over the Image tab from picture pixel `from` to `to`, as a user does.
void Drag(ui::PictureView* view, const QPointF& from, const QPointF& to) {
  // ToPicture is affine in the viewport point: invert it from two points.
  const QPointF o = view->ToPicture(QPoint(0, 0)), e = view->ToPicture(QPoint(100, 100));
  const double scale = 100 / (e.x() - o.x());
  auto screen = [&](const QPointF& p) { return ((p - o) * scale).toPoint(); };
  QWidget* viewport = view->viewport();
  QTest::mousePress(viewport, Qt::LeftButton, {}, screen(from));
  QTest::mouseMove(viewport, screen(0.5 * (from + to)));
  QTest::mouseMove(viewport, screen(to));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, screen(to));
}

TEST(ImageRegion, DrawnAroundOneOfTwoRingsTheCameraUsesIt) {
  test::TempDir dir;
  cv::Rect first, second;
  test::SampleWithTwoRings(dir, &first, &second);
  const QString file = QString::fromStdString((dir / "cal.ringcal").string());
  {
    ui::MainWindow window;
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
    ASSERT_TRUE(window.OpenDataset(QString::fromStdString(dir.path().string())));
    ASSERT_TRUE(detected.wait(20000));
    EXPECT_NE(CameraVerdict(window, 0).find("2 rings in view"), std::string::npos)
        << CameraVerdict(window, 0);
    // The detector's verdict names the manifest's key; the workbench says how to draw one here.
    EXPECT_TRUE(window.session()->poses()[0].camera.needs_region);
    EXPECT_NE(CameraVerdict(window, 0).find("Draw region"), std::string::npos)
        << CameraVerdict(window, 0);
    window.SelectPose(0);
    window.ShowView(ui::MainWindow::kImageView);
    QApplication::processEvents();

    // Escape leaves region mode; Draw region, then a drag: the rectangle, not a pan.
    QTest::mouseClick(window.roi_button(), Qt::LeftButton);
    EXPECT_TRUE(window.image_tab()->region_mode());
    QTest::keyClick(window.roi_button(), Qt::Key_Escape);
    EXPECT_FALSE(window.image_tab()->region_mode());
    EXPECT_FALSE(window.roi_button()->isChecked());
    QTest::mouseClick(window.roi_button(), Qt::LeftButton);
    EXPECT_TRUE(window.image_tab()->region_mode());
    Drag(window.image_tab(), QPointF(first.x, first.y),
         QPointF(first.x + first.width, first.y + first.height));
    EXPECT_FALSE(window.image_tab()->region_mode());  // one rectangle, then panning again
    EXPECT_FALSE(window.roi_button()->isChecked());
    ASSERT_TRUE(detected.wait(20000));
    const auto& roi = window.session()->dataset().poses[0].image_roi;
    ASSERT_TRUE(roi.has_value());
    EXPECT_NEAR(roi->x, first.x, 2);
    EXPECT_NEAR(roi->y, first.y, 2);
    EXPECT_NEAR(roi->width, first.width, 3);
    EXPECT_NEAR(roi->height, first.height, 3);
    EXPECT_EQ(CameraVerdict(window, 0), "ok");
    EXPECT_TRUE(window.dirty());
    // For the README's picture: RINGCAL_SCREENSHOT_DIR=docs/screenshots.
    if (const char* shots = std::getenv("RINGCAL_SCREENSHOT_DIR")) {
      QTest::qWait(300);  // the window laid out as a user would see it
      window.grab().save(QString(shots) + "/image_roi.png");
    }

    // Undone: the whole image again, and the verdict with it.
    window.undo_stack()->undo();
    ASSERT_TRUE(detected.wait(20000));
    EXPECT_FALSE(window.session()->dataset().poses[0].image_roi.has_value());
    EXPECT_NE(CameraVerdict(window, 0).find("2 rings in view"), std::string::npos);
    window.undo_stack()->redo();
    ASSERT_TRUE(detected.wait(20000));
    EXPECT_EQ(CameraVerdict(window, 0), "ok");
    ASSERT_TRUE(window.SaveSession(file));
  }
  // The session file brings the region back, and the dataset on disk was not touched.
  EXPECT_EQ(test::ReadText(dir / "dataset.yaml").find("image_roi"), std::string::npos);
  ui::MainWindow again;
  again.show();
  QSignalSpy detected(&again, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(again.OpenSession(file));
  ASSERT_TRUE(detected.wait(20000));
  ASSERT_TRUE(again.session()->dataset().poses[0].image_roi.has_value());
  EXPECT_EQ(CameraVerdict(again, 0), "ok");
  EXPECT_FALSE(again.session()->dataset().poses[1].image_roi.has_value());

  // Written back into the dataset for the command line, the manifest as it was kept beside it.
  const std::string before = test::ReadText(dir / "dataset.yaml");
  ASSERT_TRUE(again.SaveManifest());
  EXPECT_EQ(test::ReadText(dir / "dataset.yaml.bak"), before);
  auto written = ReadDatasetManifest(dir.path());
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_EQ(written->poses[0].image_roi, again.session()->dataset().poses[0].image_roi);
  EXPECT_FALSE(written->poses[1].image_roi.has_value());
  EXPECT_EQ(written->poses.size(), 8u);
}

// A folder paired by name gets its first manifest; when the old one cannot be kept, the manifest
// stays as it is and a dialog says why.
TEST(ImageRegion, SaveManifestWritesOneAndKeepsTheOldOrSaysWhyNot) {
  test::TempDir dir;
  test::MakeDataset(dir);
  ui::MainWindow window;
  window.show();
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(dir.path().string())));
  ASSERT_TRUE(detected.wait(20000));
  ASSERT_TRUE(window.SaveManifest());
  EXPECT_FALSE(std::filesystem::exists(dir / "dataset.yaml.bak"));
  auto written = ReadDatasetManifest(dir.path());
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_EQ(written->poses.size(), 2u);

  const std::string first = test::ReadText(dir / "dataset.yaml");
  std::filesystem::create_directory(dir / "dataset.yaml.bak");  // a copy cannot go there
  QSignalSpy errors(&window, &ui::MainWindow::errorReported);
  EXPECT_FALSE(window.SaveManifest());
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.front().front().toString().contains("dataset.yaml.bak"));
  EXPECT_EQ(test::ReadText(dir / "dataset.yaml"), first);
}

// A simulated second target beside the first: the lidar refuses to guess; Pick target and a click
// on the true target's points give the pose a box, shown in the view, in which the lidar finds
// the target; undo takes it away.
TEST(LidarRegion, PickingTheTargetInThe3dViewGivesThePoseABox) {
  test::TempDir dir;
  const sim::SimulationOptions o = test::SecondTargetOptions();
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "ds").ok());
  const auto truth = nlohmann::json::parse(test::ReadText(dir / "ds/truth_poses.json"));
  ui::MainWindow window;
  window.resize(1600, 960);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString((dir / "ds").string())));
  ASSERT_TRUE(detected.wait(20000));
  int row = -1;
  for (size_t i = 0; i < window.session()->poses().size() && row < 0; ++i)
    if (window.session()->poses()[i].lidar.verdict.find("2 boards") != std::string::npos)
      row = static_cast<int>(i);
  ASSERT_GE(row, 0) << "no pose where the lidar saw both targets";
  EXPECT_TRUE(window.session()->poses()[row].lidar.needs_region);
  const QString lidar_tip =
      window.pose_model()->index(row, ui::PoseTableModel::kLidar).data(Qt::ToolTipRole).toString();
  EXPECT_TRUE(lidar_tip.contains("Pick target")) << lidar_tip.toStdString();
  const auto& t = truth["poses"][row];
  const Eigen::Vector3d target(t["centre_lidar"][0], t["centre_lidar"][1], t["centre_lidar"][2]);

  window.SelectPose(row);
  window.ShowView(ui::MainWindow::kLidarView);
  QApplication::processEvents();
  ui::LidarView* view = window.lidar_view();
  EXPECT_EQ(view->ActorCount("roi"), 0);
  // A scan point on the target board, beside its hole: where a user clicks.
  auto scan = ReadScan(dir / "ds" / window.session()->dataset().poses[row].scans[0]);
  ASSERT_TRUE(scan.ok());
  std::optional<Eigen::Vector3d> on_board;
  for (const ScanPoint& p : scan->points) {
    const double d = (Eigen::Vector3d(p.x, p.y, p.z) - target).norm();
    if (d > 0.27 && d < 0.35) on_board = Eigen::Vector3d(p.x, p.y, p.z);
  }
  ASSERT_TRUE(on_board.has_value());
  const QPoint click = view->WidgetPointOf(*on_board);
  ASSERT_TRUE(view->vtk_widget()->rect().contains(click));
  const auto picked = view->PickAt(click);
  ASSERT_TRUE(picked.has_value());
  EXPECT_LT((*picked - *on_board).norm(), 0.3);
  // A click in the middle of the hole means the target, not what lies behind it: a point of the
  // ring (at this zoom the picker's tolerance reaches it) or the target's own along the ray
  // (pipeline::TargetAlongRay, tested on its own in LidarRoi).
  const QPoint in_hole = view->WidgetPointOf(target);
  ASSERT_TRUE(view->vtk_widget()->rect().contains(in_hole));
  const auto meant = view->PickAt(in_hole);
  ASSERT_TRUE(meant.has_value());
  const double outer = window.session()->dataset().target.outer_radius;
  EXPECT_LT((*meant - target).norm(), outer + 0.05) << meant->transpose();

  QTest::mouseClick(view->pick_button(), Qt::LeftButton);
  QTest::mouseClick(view->vtk_widget(), Qt::LeftButton, {}, click);
  EXPECT_FALSE(view->pick_button()->isChecked());
  ASSERT_TRUE(detected.wait(20000));
  const pipeline::PoseState& pose = window.session()->poses()[static_cast<size_t>(row)];
  ASSERT_TRUE(window.session()->dataset().poses[row].lidar_roi.has_value());
  EXPECT_TRUE(pose.lidar.usable) << pose.lidar.verdict;
  EXPECT_LT((pose.lidar.centre - target).norm(), 0.01);
  EXPECT_EQ(view->ActorCount("roi"), 6);  // two faces, four edges
  if (const char* shots = std::getenv("RINGCAL_SCREENSHOT_DIR")) {
    QTest::qWait(300);  // the window laid out as a user would see it
    window.grab().save(QString(shots) + "/lidar_roi.png");
  }

  window.undo_stack()->undo();
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_FALSE(window.session()->dataset().poses[row].lidar_roi.has_value());
  EXPECT_NE(window.session()->poses()[row].lidar.verdict.find("2 boards"), std::string::npos);
  EXPECT_EQ(view->ActorCount("roi"), 0);
}

}  // namespace
}  // namespace ringcal
