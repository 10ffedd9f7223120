// The workbench's views and panels: the image view's layers, zoom and overlay controls, the
// table and summary on a wide window, the solver's warnings, the views the program offers.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDropEvent>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProcess>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <QUrl>
#include <QWheelEvent>
#include <filesystem>
#include <fstream>

#include "io/result.h"
#include "main_window.h"
#include "parameters_panel.h"
#include "picture_view.h"
#include "pose_table_model.h"
#include "residual_chart.h"
#include "sim/simulator.h"
#include "start_page.h"
#include "test_util.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

// Pixels of the picture close to the image view's ellipse green.
int GreenPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += c.green() > 180 && c.red() < 120 && c.blue() < 120;
    }
  return n;
}

TEST(Workbench, ImageLayersToggleZoomAndOverlayControls) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  test::OpenAndCalibrateSample(window, done);
  auto picture = [&] { return window.image_view()->pixmap(Qt::ReturnByValue).toImage(); };
  window.image_tab()->SetZoom(1.0);  // the layers at the image's own pixels
  const int with_ellipses = GreenPixels(picture());
  EXPECT_GT(with_ellipses, 60);  // two ellipses of some 30-40 px radius, 1.2 px wide
  QCheckBox* ellipses = nullptr;
  QCheckBox* centre = nullptr;
  for (QCheckBox* box : window.image_tab()->findChildren<QCheckBox*>()) {
    if (box->text() == "Ellipses") ellipses = box;
    if (box->text() == "Centre") centre = box;
  }
  ASSERT_TRUE(ellipses && centre);
  ellipses->setChecked(false);
  centre->setChecked(false);
  EXPECT_LT(GreenPixels(picture()), with_ellipses / 10);
  ellipses->setChecked(true);
  EXPECT_EQ(GreenPixels(picture()) > with_ellipses / 2, true);
  // Zoom: twice the pixels.
  window.image_tab()->SetZoom(2.0);
  EXPECT_EQ(picture().width(), 1280);
  window.image_tab()->SetZoom(1.0);
  EXPECT_EQ(picture().width(), 640);
  // Ctrl + wheel steps through the box's percentages: 100 % up to 150 %.
  QWheelEvent wheel(QPointF(10, 10), QPointF(10, 10), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(window.image_tab()->findChild<QScrollArea*>()->viewport(), &wheel);
  EXPECT_DOUBLE_EQ(window.image_tab()->zoom(), 1.5);
  // Overlay: a lower opacity draws another picture.
  window.ShowView(ui::MainWindow::kOverlayView);
  const QImage before = window.overlay_view()->pixmap(Qt::ReturnByValue).toImage();
  auto* opacity = window.findChild<QSlider*>("overlayOpacity");
  ASSERT_NE(opacity, nullptr);
  opacity->setValue(20);
  const QImage after = window.overlay_view()->pixmap(Qt::ReturnByValue).toImage();
  ASSERT_EQ(before.size(), after.size());
  EXPECT_NE(before, after);
}

TEST(Workbench, OnAWideWindowTheTableAndTheSummaryShowWhole) {
  for (const int width : {1600, 1280}) {
    SCOPED_TRACE(width);
    ui::MainWindow window;
    window.resize(width, 960);
    window.show();
    QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
    test::OpenAndCalibrateSample(window, done);
    QApplication::processEvents();  // the docks' new widths
    // No column of the pose table and no line of the summary is cut: nothing left to scroll to.
    EXPECT_EQ(window.pose_view()->horizontalScrollBar()->maximum(), 0);
    EXPECT_EQ(window.results_view()->horizontalScrollBar()->maximum(), 0);
    EXPECT_TRUE(window.results_view()->toPlainText().contains("quaternion xyzw"));
    // The picture tab keeps a useful width between the docks.
    EXPECT_GT(window.image_tab()->width(), width > 1400 ? 600 : 400);
  }
}

TEST(Workbench, TheSolversWarningsShowWrappedUnderTheSummary) {
  ui::MainWindow window;
  window.resize(1280, 960);
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  test::OpenAndCalibrateSample(window, done);
  QLabel* warnings = window.result_warnings();
  ASSERT_NE(warnings, nullptr);
  EXPECT_FALSE(warnings->isVisible());  // 8 poses: nothing to warn of
  // Three poses rejected: 5 left, fewer than the 6 recommended.
  for (int row : {0, 1, 2}) {
    ASSERT_TRUE(
        window.pose_model()->setData(window.pose_model()->index(row, ui::PoseTableModel::kUse),
                                     Qt::Unchecked, Qt::CheckStateRole));
    ASSERT_TRUE(done.wait(30000));
  }
  QApplication::processEvents();
  ASSERT_TRUE(warnings->isVisible());
  EXPECT_TRUE(warnings->text().startsWith("Warning: only 5 poses used"))
      << warnings->text().toStdString();
  // Whole, wrapped to the dock, and no longer a line of the table.
  EXPECT_TRUE(warnings->text().contains("rests on few residuals"));
  EXPECT_GT(warnings->height(), 2 * warnings->fontMetrics().height());
  EXPECT_LE(warnings->width(), window.results_view()->width());
  EXPECT_FALSE(window.results_view()->toPlainText().contains("warning"));
  // One pose back: 6, and the warning goes.
  window.undo_stack()->undo();
  ASSERT_TRUE(done.wait(30000));
  QApplication::processEvents();
  EXPECT_FALSE(warnings->isVisible());
}

TEST(Workbench, TheProgramRefusesAViewItDoesNotHave) {
  QProcess gui;
  gui.start(RINGCAL_GUI, {"--tab", "stereo"});
  ASSERT_TRUE(gui.waitForFinished(20000));
  EXPECT_EQ(gui.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(gui.exitCode(), 2);
  const QString err = QString::fromLocal8Bit(gui.readAllStandardError());
  EXPECT_TRUE(err.contains("--tab stereo: no such view")) << err.toStdString();
}

}  // namespace
}  // namespace ringcal
