// The workbench refuses, in red and with no transform, what the engine cannot trust.
#include <gtest/gtest.h>

#include <QLabel>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTest>
#include <cstdlib>
#include <filesystem>

#include "io/result.h"
#include "main_window.h"
#include "pose_table_model.h"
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
  // The table says which poses disagree: with two against two, each of the four, tinted, the
  // chi-square in the tooltip.
  const ui::PoseTableModel* model = window.pose_model();
  auto status = [&](const std::string& id) {
    for (int row = 0; row < model->rowCount(); ++row)
      if (model->rows()[static_cast<size_t>(row)].id == id) {
        const ui::PoseRow& r = model->rows()[static_cast<size_t>(row)];
        const QModelIndex cell = model->index(row, ui::PoseTableModel::kStatus);
        if (ui::DoubtOf(r) != ui::PoseDoubt::kNone) {
          EXPECT_TRUE(model->data(cell, Qt::BackgroundRole).isValid()) << id;
          EXPECT_TRUE(model->data(cell, Qt::ToolTipRole).toString().contains("chi-square")) << id;
        }
        return model->data(cell).toString().toStdString();
      }
    return std::string("no such pose");
  };
  for (const PoseOutcome& p : truth->poses)
    if (!p.used || p.id == good[0] || p.id == good[1]) {
      EXPECT_EQ(status(p.id), "disagrees");
    }
  EXPECT_TRUE(window.guidance()->text().startsWith("Calibration refused"))
      << window.guidance()->text().toStdString();
  if (const char* shots = std::getenv("RINGCAL_UI_SCREENSHOTS"))
    window.grab().save(QString::fromUtf8(shots) + "/refused.png");

  // With the good poses back the same window calibrates, and the red state goes.
  for (size_t i = 2; i < good.size(); ++i) window.ApplyUse(QString::fromStdString(good[i]), true);
  // Once the last job has let go. (Not QTRY_VERIFY: it calls Calibrate() again after it started,
  // and its failure is QtTest's, which GoogleTest never sees.)
  bool started = false;
  for (int i = 0; i < 200 && !started; ++i) {
    started = window.Calibrate();
    if (!started) QTest::qWait(100);
  }
  ASSERT_TRUE(started);
  const int before = done.count();  // ticking poses may have run solves of their own
  ASSERT_TRUE(done.count() > before || done.wait(60000));
  EXPECT_TRUE(done.last()[0].toBool());
  EXPECT_TRUE(window.results_view()->toPlainText().contains("T_camera_lidar"));
  EXPECT_TRUE(window.results_view()->styleSheet().isEmpty());
  // Now the mismatched pair is set aside, tinted and saying so, and the good poses are not.
  for (const PoseOutcome& p : truth->poses)
    // The relative outlier test or the consistency gate left them out; either says they disagree.
    EXPECT_NE(status(p.id).find(p.used ? "used" : "disagrees"), std::string::npos)
        << p.id << ": " << status(p.id);
  // The accuracy statement and the next pose, in the results and the "what next" line.
  const QString kept_text = window.results_view()->toPlainText();
  EXPECT_TRUE(kept_text.contains("prediction (leave-one-out")) << kept_text.toStdString();
  EXPECT_TRUE(kept_text.contains("1-sigma at")) << kept_text.toStdString();
  EXPECT_TRUE(window.guidance()->text().contains("Next pose: the board"))
      << window.guidance()->text().toStdString();
  if (const char* shots = std::getenv("RINGCAL_UI_SCREENSHOTS"))
    window.grab().save(QString::fromUtf8(shots) + "/kept.png");
}

}  // namespace
}  // namespace ringcal
