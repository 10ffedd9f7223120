// The workbench refuses, in red and with no transform, what the engine cannot trust.
#include <gtest/gtest.h>

#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTest>
#include <cstdlib>
#include <filesystem>

#include "io/result.h"
#include "main_window.h"
#include "sim/simulator.h"
#include "test_util.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

// The case: of ten simulated poses, two exchange their images; the operator turns off
// all the good poses but two, which leaves two good and two mismatched. No three agree: the
// workbench says so in a dialog and shows the refusal, red, where the transform would be.
TEST(TrustUi, TwoGoodAndTwoMismatchedPosesShowTheRefusedStateAndNoTransform) {
  test::TempDir dir;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.seed = 5;
  o.poses = 10;
  o.scans_per_pose = 3;
  o.faults.mismatched_pairs = 1;
  auto sim = sim::SimulateDataset(o, dir / "ds");
  ASSERT_TRUE(sim.ok()) << sim.message();
  auto truth = ReadResult(sim->ground_truth);
  ASSERT_TRUE(truth.ok()) << truth.message();
  std::vector<std::string> good;
  for (const PoseOutcome& p : truth->poses)
    if (p.used) good.push_back(p.id);
  ASSERT_EQ(good.size(), 8u);

  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy errors(&window, &ui::MainWindow::errorReported);
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(sim->dataset.string())));
  ASSERT_TRUE(detected.wait(60000));
  for (size_t i = 2; i < good.size(); ++i) window.ApplyUse(QString::fromStdString(good[i]), false);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(60000));
  EXPECT_FALSE(done[0][0].toBool());  // no result
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors[0][0].toString().startsWith("the poses disagree"))
      << errors[0][0].toString().toStdString();
  const QString shown = window.results_view()->toPlainText();
  EXPECT_TRUE(shown.startsWith("Calibration refused: the poses disagree")) << shown.toStdString();
  EXPECT_TRUE(shown.contains("no consistent set of 3")) << shown.toStdString();
  EXPECT_FALSE(shown.contains("T_camera_lidar")) << shown.toStdString();
  EXPECT_TRUE(window.results_view()->styleSheet().contains("color")) << "not shown in red";
  if (const char* shots = std::getenv("RINGCAL_UI_SCREENSHOTS"))
    window.grab().save(QString::fromUtf8(shots) + "/refused.png");

  // With the good poses back the same window calibrates, and the red state goes.
  for (size_t i = 2; i < good.size(); ++i) window.ApplyUse(QString::fromStdString(good[i]), true);
  QTRY_VERIFY_WITH_TIMEOUT(window.Calibrate(), 20000);  // once the last job has let go
  ASSERT_TRUE(done.wait(60000));
  EXPECT_TRUE(done[1][0].toBool());
  EXPECT_TRUE(window.results_view()->toPlainText().contains("T_camera_lidar"));
  EXPECT_TRUE(window.results_view()->styleSheet().isEmpty());
}

}  // namespace
}  // namespace ringcal
