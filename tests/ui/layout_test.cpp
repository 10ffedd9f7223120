// The workbench's layout on a small and a large screen after a calibration (issue 22, defect 11):
// the pose table shows all its columns, the summary needs no sideways scrolling, the chart's
// title and the image tab's toggles are whole; a window made wider gives the summary its width.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QHeaderView>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>

#include "main_window.h"
#include "picture_view.h"
#include "residual_chart.h"
#include "sim/simulator.h"
#include "test_util.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

void ExpectWhole(ui::MainWindow& window, const QSize& size) {
  QTest::qWait(200);  // the docks are fitted once the window's layout has settled
  const std::string at = std::to_string(size.width()) + "x" + std::to_string(size.height());
  QTableView* table = window.pose_view();
  EXPECT_LE(table->horizontalHeader()->length(), table->viewport()->width() + 1) << at;
  EXPECT_EQ(table->horizontalScrollBar()->maximum(), 0) << at << ": the table scrolls sideways";
  EXPECT_EQ(window.results_view()->horizontalScrollBar()->maximum(), 0)
      << at << ": the summary scrolls sideways";
  EXPECT_TRUE(window.residual_chart()->isVisible()) << at;
  EXPECT_TRUE(window.residual_chart()->TitleFits())
      << at << ": " << window.residual_chart()->Title().toStdString();
  // The picture keeps its share of the height under a summary, warnings and a chart of many
  // poses (the chart scrolls).
  EXPECT_GT(window.image_tab()->height(), size.height() * 2 / 5)
      << at << ": the picture is " << window.image_tab()->height() << " px tall";
  for (QCheckBox* box : window.image_tab()->findChildren<QCheckBox*>())
    EXPECT_TRUE(box->isVisible()) << at << ": '" << box->text().toStdString()
                                  << "' folded into the tool bar's menu";
}

TEST(Layout, NothingIsCutOnASmallOrALargeScreenAfterCalibrating) {
  for (const QSize size : {QSize(1024, 700), QSize(1920, 1080)}) {
    ui::MainWindow window;
    window.resize(size);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
    test::OpenAndCalibrateSample(window, done);
    ASSERT_TRUE(done[0][0].toBool());
    ExpectWhole(window, size);
  }
}

// Poses the solver left out put long reasons in the summary's verdict column and metres into the
// chart, twenty poses make the chart tall: still nothing cut on the small screen.
TEST(Layout, PosesLeftOutCutNothingOnASmallScreen) {
  test::TempDir dir;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.poses = 20;
  o.faults.mismatched_pairs = 1;
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "ds").ok());
  ui::MainWindow window;
  window.resize(1024, 700);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString((dir / "ds").string())));
  ASSERT_TRUE(detected.wait(20000));
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(30000));
  ASSERT_TRUE(window.last_result().has_value());
  int left_out = 0;
  for (const PoseOutcome& p : window.last_result()->poses) left_out += !p.used;
  ASSERT_EQ(left_out, 2);  // the mismatched pair
  ExpectWhole(window, QSize(1024, 700));
}

TEST(Layout, AWindowMadeWiderGivesTheDocksTheirContentsWidth) {
  ui::MainWindow window;
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  test::OpenAndCalibrateSample(window, done);
  for (const QSize size : {QSize(1024, 700), QSize(1900, 1000), QSize(1500, 900)}) {
    window.resize(size);
    ExpectWhole(window, size);
  }
}

}  // namespace
}  // namespace ringcal
