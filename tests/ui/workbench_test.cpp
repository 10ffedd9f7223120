// The workbench around the views: the start page and its recent list, drag and drop, a dataset
// with a corrupt scan or a partly hidden ring, thumbnails after a cancelled detection and after
// calibrating, rejections and parameter edits with undo and redo.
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
#include "job_runner.h"
#include "main_window.h"
#include "parameters_panel.h"
#include "picture_view.h"
#include "pipeline/session_file.h"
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

// Edits made while a solve runs wait in one queue: a session saved meanwhile holds them, they are
// applied together when it ends and one solve follows; edits undone before the job ended take no
// job at all, and a cancelled job's edits are applied without starting another.
TEST(Workbench, EditsMadeDuringAJobAreAppliedTogetherAndUndoneOnesTakeNothing) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  test::OpenAndCalibrateSample(window, done);
  auto use = [&](int row) { return window.pose_model()->index(row, ui::PoseTableModel::kUse); };
  const std::string id3 = window.session()->dataset().poses[3].id;
  const auto* log = window.findChild<QPlainTextEdit*>("log");
  auto* undo = window.findChild<QAction*>("undoAction");
  ASSERT_TRUE(undo);

  // Rejected during a solve: saved with the session, applied after it, one solve more.
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(window.jobs()->busy());
  ASSERT_TRUE(window.pose_model()->setData(use(3), Qt::Unchecked, Qt::CheckStateRole));
  EXPECT_TRUE(window.session()->rejected().empty());  // the worker's until it ends
  test::TempDir dir;
  ASSERT_TRUE(window.SaveSession(QString::fromStdString((dir / "s.ringcal").string())));
  auto saved = pipeline::ReadSessionFile(dir / "s.ringcal");
  ASSERT_TRUE(saved.ok()) << saved.message();
  EXPECT_EQ(saved->rejected.count(id3), 1u);
  ASSERT_TRUE(done.wait(30000));  // the solve running
  EXPECT_TRUE(log->toPlainText().contains("1 edit(s) made during the job applied"))
      << log->toPlainText().toStdString();
  ASSERT_TRUE(done.wait(30000));  // the one the rejection takes
  EXPECT_EQ(window.session()->rejected().count(id3), 1u);
  EXPECT_EQ(Cell(window, 3, ui::PoseTableModel::kStatus), "rejected");

  // Ticked again and undone while a solve runs: nothing changed, no solve follows.
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(window.pose_model()->setData(use(3), Qt::Checked, Qt::CheckStateRole));
  undo->trigger();
  ASSERT_TRUE(done.wait(30000));
  EXPECT_FALSE(window.jobs()->busy());
  EXPECT_FALSE(done.wait(1500));
  EXPECT_EQ(window.session()->rejected().count(id3), 1u);

  // Ticked again during a solve that is then cancelled: applied, and no job started for it.
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(window.pose_model()->setData(use(3), Qt::Checked, Qt::CheckStateRole));
  window.CancelJob();
  ASSERT_TRUE(done.wait(30000));
  EXPECT_FALSE(window.jobs()->busy());
  EXPECT_TRUE(window.session()->rejected().empty());
  EXPECT_FALSE(done.wait(1500));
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

}  // namespace
}  // namespace ringcal
