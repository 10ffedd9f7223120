// The workbench around the views: the start page and its recent list, drag and drop, a dataset
// with a corrupt scan.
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

namespace fs = std::filesystem;
using test::Cell;

TEST(Workbench, StartsOnTheStartPageAndListsWhatWasOpened) {
  {
    ui::MainWindow window;
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    EXPECT_TRUE(window.showing_start_page());
    test::OpenSample(window);
    EXPECT_FALSE(window.showing_start_page());
  }
  // The next window's start page offers the sample again; activating it opens it.
  ui::MainWindow again;
  again.show();
  QListWidget* recent = again.start_page()->recent_list();
  ASSERT_GE(recent->count(), 1);
  EXPECT_EQ(recent->item(0)->data(Qt::UserRole).toString().toStdString(),
            test::SampleDir().string());
  QSignalSpy detected(&again, &ui::MainWindow::detectionFinished);
  emit recent->itemActivated(recent->item(0));
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(again.pose_model()->rowCount(), 8);
}

TEST(Workbench, AFolderDroppedOnTheWindowOpens) {
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(test::SampleDir().string()))});
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(window.pose_model()->rowCount(), 8);
}

// Issue 22 defects 4 and 5: a scan cut short is left out of its pose, whose camera side and
// other scans stand; a scan the manifest names but that is not there fails its pose at most, not
// the dataset.
TEST(Workbench, AnUnreadableScanIsLeftOutOfItsPoseAndTheRestCalibrates) {
  test::TempDir dir;
  const fs::path ds = dir / "ds";
  fs::copy(test::SampleDir(), ds, fs::copy_options::recursive);
  {
    std::ofstream broken(ds / "p03/scan_002.pcd", std::ios::trunc);
    broken << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
              "WIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA binary\n\x01\x02";
  }
  fs::remove(ds / "p06/scan_001.pcd");
  ui::MainWindow window;
  window.show();
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(ds.string())));
  ASSERT_TRUE(detected.wait(20000));
  for (int row = 0; row < 8; ++row) {
    EXPECT_EQ(Cell(window, row, ui::PoseTableModel::kCamera), "ok") << row;
    EXPECT_EQ(Cell(window, row, ui::PoseTableModel::kLidar), "ok") << row;
  }
  for (const auto& [row, scan] : {std::pair{2, "scan_002.pcd"}, std::pair{5, "scan_001.pcd"}}) {
    const QString tip = window.pose_model()
                            ->index(row, ui::PoseTableModel::kLidar)
                            .data(Qt::ToolTipRole)
                            .toString();
    EXPECT_TRUE(tip.contains("left out") && tip.contains(scan)) << tip.toStdString();
  }
  // The log says which pose lost which scan and why.
  const QString log = window.findChild<QPlainTextEdit*>("log")->toPlainText();
  EXPECT_TRUE(log.contains("pose 'p03'") && log.contains("scan_002.pcd")) << log.toStdString();
  EXPECT_TRUE(log.contains("p06/scan_001.pcd' does not exist")) << log.toStdString();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(30000));
  EXPECT_TRUE(done[0][0].toBool());
  for (int row = 0; row < 8; ++row)
    EXPECT_EQ(Cell(window, row, ui::PoseTableModel::kStatus), "used") << row;
}

// Issue 22, defect 10: a detection cancelled and then resumed (by Calibrate, which detects what
// is left) ends with every thumbnail, not none.
// Issue 22, defect 14: a ring with something in front of it is said to be partly hidden (it was
// "no ring found ... ratio 0.69", which sent the user to the manifest's radii).
TEST(Workbench, APartlyHiddenRingIsSaidToBe) {
  test::TempDir dir;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.faults.occluded = 1;
  o.poses = 4;
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "ds", dir / "truth.json").ok());
  const auto truth = ReadResult(dir / "truth.json");
  ASSERT_TRUE(truth.ok()) << truth.message();
  ui::MainWindow window;
  window.show();
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString((dir / "ds").string())));
  ASSERT_TRUE(detected.wait(20000));
  int hidden = 0;
  for (int row = 0; row < 4; ++row) {
    const bool occluded =
        truth->poses[static_cast<size_t>(row)].reason.find("occluded") != std::string::npos;
    const QString tip = window.pose_model()
                            ->index(row, ui::PoseTableModel::kCamera)
                            .data(Qt::ToolTipRole)
                            .toString();
    EXPECT_EQ(Cell(window, row, ui::PoseTableModel::kCamera), occluded ? "failed" : "ok") << row;
    if (occluded) {
      EXPECT_TRUE(tip.contains("partly hidden")) << tip.toStdString();
    }
    hidden += occluded;
  }
  EXPECT_EQ(hidden, 1);
}

TEST(Workbench, ThumbnailsComeAfterADetectionCancelledAndResumed) {
  ui::MainWindow window;
  window.show();
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenSample());
  window.CancelJob();  // at once: the worker has not reached the thumbnails
  ASSERT_TRUE(detected.wait(20000));
  ASSERT_LT(window.pose_model()->thumbnail_count(), 8u);
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(30000));
  EXPECT_TRUE(done[0][0].toBool());
  ASSERT_EQ(window.pose_model()->thumbnail_count(), 8u);
  for (int row = 0; row < 8; ++row) {
    const QVariant icon =
        window.pose_model()->index(row, ui::PoseTableModel::kId).data(Qt::DecorationRole);
    ASSERT_TRUE(icon.canConvert<QImage>()) << row;
    EXPECT_EQ(icon.value<QImage>().width(), 48) << row;
  }
}

TEST(Workbench, ThumbnailsChartAndSortingByResidualAfterCalibrating) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  test::OpenAndCalibrateSample(window, done);
  ASSERT_TRUE(done[0][0].toBool());
  // Every pose has its thumbnail beside its id.
  for (int row = 0; row < 8; ++row) {
    const QVariant icon =
        window.pose_model()->index(row, ui::PoseTableModel::kId).data(Qt::DecorationRole);
    ASSERT_TRUE(icon.canConvert<QImage>()) << row;
    EXPECT_EQ(icon.value<QImage>().width(), 48) << row;
  }
  // The chart has a bar per pose with the table's residual and a leave-one-out mark.
  const auto& bars = window.residual_chart()->bars();
  ASSERT_EQ(bars.size(), 8u);
  for (int row = 0; row < 8; ++row) {
    EXPECT_EQ(bars[static_cast<size_t>(row)].id, Cell(window, row, ui::PoseTableModel::kId));
    EXPECT_NEAR(bars[static_cast<size_t>(row)].residual_mm,
                Cell(window, row, ui::PoseTableModel::kResidual).toDouble(), 0.051);
    EXPECT_GT(bars[static_cast<size_t>(row)].loo_mm, 0.0);
  }
  // A click on the Residual header sorts by it (issue 22, defect 1: the compact header took no
  // clicks), a second click the other way; the selection still names the dataset's pose.
  QHeaderView* header = window.pose_view()->horizontalHeader();
  auto click_residual = [&] {
    const int x = header->sectionViewportPosition(ui::PoseTableModel::kResidual) +
                  header->sectionSize(ui::PoseTableModel::kResidual) / 2;
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
  };
  QAbstractItemModel* shown = window.pose_view()->model();
  auto residual_at = [&](int row) {
    return shown->index(row, ui::PoseTableModel::kResidual).data().toDouble();
  };
  click_residual();
  ASSERT_EQ(header->sortIndicatorSection(), ui::PoseTableModel::kResidual);
  ASSERT_EQ(header->sortIndicatorOrder(), Qt::AscendingOrder);
  for (int row = 1; row < 8; ++row) EXPECT_GE(residual_at(row), residual_at(row - 1)) << row;
  click_residual();
  ASSERT_EQ(header->sortIndicatorOrder(), Qt::DescendingOrder);
  for (int row = 1; row < 8; ++row) EXPECT_LE(residual_at(row), residual_at(row - 1)) << row;
  click_residual();
  window.pose_view()->selectRow(7);  // the worst
  const int worst = window.CurrentPose();
  double top = 0;
  for (const auto& b : bars) top = std::max(top, b.residual_mm);
  EXPECT_NEAR(bars[static_cast<size_t>(worst)].residual_mm, top, 1e-9);
}

TEST(Workbench, RejectingUndoAndRedoResolveEachTime) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  test::OpenAndCalibrateSample(window, done);
  const QString residual = Cell(window, 0, ui::PoseTableModel::kResidual);
  auto use = [&](int row) { return window.pose_model()->index(row, ui::PoseTableModel::kUse); };
  ASSERT_TRUE(window.pose_model()->setData(use(3), Qt::Unchecked, Qt::CheckStateRole));
  ASSERT_TRUE(done.wait(30000));
  EXPECT_EQ(Cell(window, 3, ui::PoseTableModel::kStatus), "rejected");
  EXPECT_NE(Cell(window, 0, ui::PoseTableModel::kResidual), residual);
  // Through the Edit menu's actions, as a user does; each is logged (issue 22, defect 12).
  auto* undo = window.findChild<QAction*>("undoAction");
  auto* redo = window.findChild<QAction*>("redoAction");
  ASSERT_TRUE(undo && redo);
  ASSERT_TRUE(undo->isEnabled());
  EXPECT_FALSE(redo->isEnabled());
  const QString undo_label = undo->text();
  EXPECT_TRUE(undo_label.startsWith("&Undo ") && undo_label.size() > 6) << undo_label.toStdString();
  undo->trigger();
  ASSERT_TRUE(done.wait(30000));
  EXPECT_EQ(Cell(window, 3, ui::PoseTableModel::kStatus), "used");
  EXPECT_EQ(use(3).data(Qt::CheckStateRole).toInt(), Qt::Checked);
  EXPECT_EQ(Cell(window, 0, ui::PoseTableModel::kResidual), residual);  // the same solve again
  const auto* log = window.findChild<QPlainTextEdit*>("log");
  EXPECT_TRUE(log->toPlainText().contains("undone: " + undo_label.mid(6)))
      << log->toPlainText().toStdString();
  ASSERT_TRUE(redo->isEnabled());
  redo->trigger();
  ASSERT_TRUE(done.wait(30000));
  EXPECT_EQ(Cell(window, 3, ui::PoseTableModel::kStatus), "rejected");
  EXPECT_EQ(use(3).data(Qt::CheckStateRole).toInt(), Qt::Unchecked);
  EXPECT_TRUE(log->toPlainText().contains("redone: " + undo_label.mid(6)))
      << log->toPlainText().toStdString();
}

TEST(Workbench, ParameterEditsRerunWhatDependsOnThemAndUndo) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  test::OpenAndCalibrateSample(window, done);
  detected.clear();
  done.clear();
  // A solver parameter: solved again, not detected again.
  auto* method = window.parameters()->findChild<QComboBox*>("method");
  ASSERT_NE(method, nullptr);
  method->setCurrentIndex(method->findData("arun"));
  ASSERT_TRUE(done.wait(30000));
  EXPECT_EQ(detected.count(), 0);
  EXPECT_EQ(window.session()->options().solver.method, extrinsic::Method::kArun);
  // A detection parameter: the sample's 4 layers no longer suffice, every lidar side fails, and
  // the solve that follows says it is not possible.
  auto* layers = window.parameters()->findChild<QSpinBox*>("min_layers_on_hole");
  ASSERT_NE(layers, nullptr);
  const int before = layers->value();
  layers->setValue(5);
  ASSERT_TRUE(detected.wait(30000));
  ASSERT_TRUE(done.wait(30000));
  EXPECT_FALSE(done.last()[0].toBool());
  EXPECT_EQ(Cell(window, 0, ui::PoseTableModel::kLidar), "failed");
  // The reason is a sentence, wrapped to the dock; the summary after the undo is a table, not.
  EXPECT_TRUE(window.results_view()->toPlainText().startsWith("Calibration not possible"));
  EXPECT_EQ(window.results_view()->lineWrapMode(), QPlainTextEdit::WidgetWidth);
  // Undo: the old minimum again, detected and solved again.
  window.undo_stack()->undo();
  ASSERT_TRUE(detected.wait(30000));
  ASSERT_TRUE(done.wait(30000));
  EXPECT_TRUE(done.last()[0].toBool());
  EXPECT_EQ(Cell(window, 0, ui::PoseTableModel::kLidar), "ok");
  EXPECT_EQ(layers->value(), before);
  EXPECT_EQ(window.results_view()->lineWrapMode(), QPlainTextEdit::NoWrap);
}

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
  window.ShowView(1);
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
