// What carries over when the workbench opens one thing after another: a session reopened shows
// what it showed when saved, a session file moved away from its dataset still finds it (or asks),
// unsaved changes are not dropped without asking, and one dataset's parameters do not follow the
// user to the next. Issue 22, defects 2, 3, 6 and 7.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableView>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <filesystem>

#include "main_window.h"
#include "parameters_panel.h"
#include "picture_view.h"
#include "pose_table_model.h"
#include "residual_chart.h"
#include "test_util.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;
using test::Cell;

// Answers the next modal question with `button` once it shows; counts the questions answered.
struct Answer {
  explicit Answer(QMessageBox::StandardButton button) {
    QTimer::singleShot(0, &guard, [this, button] { Poll(button); });
  }
  void Poll(QMessageBox::StandardButton button) {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) {
      if (++polls < 200) QTimer::singleShot(10, &guard, [this, button] { Poll(button); });
      return;
    }
    text = box->text();
    box->button(button)->click();
    ++answered;
  }
  QObject guard;  // its timers go with it
  int polls = 0, answered = 0;
  QString text;
};

// The sample copied to `dir`/ds, calibrated (p05 rejected), and saved as `dir`/cal.ringcal; the
// results text, warnings and chart bars it showed.
struct Saved {
  QString text, warnings;
  std::vector<ui::ResidualBar> bars;
};

Saved CalibrateAndSave(const fs::path& dataset, const QString& file) {
  Saved saved;
  ui::MainWindow window;
  window.show();
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  EXPECT_TRUE(window.OpenDataset(QString::fromStdString(dataset.string())));
  EXPECT_TRUE(detected.wait(20000));
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  window.pose_view()->selectRow(4);
  window.ToggleSelectedPose();
  EXPECT_TRUE(window.Calibrate());
  EXPECT_TRUE(done.wait(30000));
  EXPECT_TRUE(window.SaveSession(file));
  saved.text = window.results_view()->toPlainText();
  saved.warnings = window.result_warnings()->text();
  saved.bars = window.residual_chart()->bars();
  return saved;
}

TEST(Reopening, ASessionShowsTheSummaryChartAndWarningsItWasSavedWith) {
  test::TempDir dir;
  const QString file = QString::fromStdString((dir / "cal.ringcal").string());
  const Saved saved = CalibrateAndSave(test::SampleDir(), file);
  ASSERT_TRUE(saved.text.contains("loo[mm]"));
  int with_loo = 0;
  for (const ui::ResidualBar& b : saved.bars) with_loo += b.loo_mm > 0;
  ASSERT_GE(with_loo, 5);  // the sample's solve computes the leave-one-out shifts

  ui::MainWindow again;
  again.show();
  QSignalSpy detected(&again, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(again.OpenSession(file));
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(again.results_view()->toPlainText().toStdString(), saved.text.toStdString());
  EXPECT_EQ(again.result_warnings()->text().toStdString(), saved.warnings.toStdString());
  const auto& bars = again.residual_chart()->bars();
  ASSERT_EQ(bars.size(), saved.bars.size());
  for (size_t i = 0; i < bars.size(); ++i) {
    EXPECT_EQ(bars[i].id, saved.bars[i].id);
    EXPECT_NEAR(bars[i].residual_mm, saved.bars[i].residual_mm, 1e-9);
    EXPECT_NEAR(bars[i].loo_mm, saved.bars[i].loo_mm, 1e-9) << i;
  }
}

TEST(Reopening, ASessionFileMovedAwayFindsItsDatasetOrAsksWhereItIs) {
  test::TempDir dir;
  fs::copy(test::SampleDir(), dir / "ds", fs::copy_options::recursive);
  fs::create_directories(dir / "a/b");
  const QString file = QString::fromStdString((dir / "a/b/cal.ringcal").string());
  CalibrateAndSave(dir / "ds", file);

  // Copied elsewhere: its relative path names nothing, the dataset is where it was.
  fs::create_directories(dir / "elsewhere");
  fs::copy_file(dir / "a/b/cal.ringcal", dir / "elsewhere/cal.ringcal");
  {
    ui::MainWindow window;
    window.show();
    int asked = 0;
    window.SetDatasetLocator([&](const QString&) { return ++asked, QString(); });
    QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
    ASSERT_TRUE(
        window.OpenSession(QString::fromStdString((dir / "elsewhere/cal.ringcal").string())));
    ASSERT_TRUE(detected.wait(20000));
    EXPECT_EQ(asked, 0);
    EXPECT_EQ(window.session()->dataset().root, dir / "ds");
    const QString status = window.statusBar()->currentMessage();
    EXPECT_FALSE(status.contains("..")) << status.toStdString();
    EXPECT_TRUE(status.contains(QString::fromStdString((dir / "ds").string())))
        << status.toStdString();
  }
  // The dataset moved too: the user is asked, and the place they give is the session's now.
  fs::rename(dir / "ds", dir / "moved");
  QString missing;
  ui::MainWindow window;
  window.show();
  window.SetDatasetLocator([&](const QString& m) {
    missing = m;
    return QString::fromStdString((dir / "moved").string());
  });
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenSession(file));
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_TRUE(missing.endsWith("ds")) << missing.toStdString();
  EXPECT_EQ(window.session()->dataset().root, dir / "moved");
  EXPECT_EQ(Cell(window, 4, ui::PoseTableModel::kStatus), "rejected");
  EXPECT_TRUE(window.dirty());  // the new place is saved with the session
  // And a user who does not locate it: nothing opens, the log says why.
  ui::MainWindow other;
  other.SetDatasetLocator([](const QString&) { return QString(); });
  fs::rename(dir / "moved", dir / "gone");
  EXPECT_FALSE(other.OpenSession(file));
  EXPECT_EQ(other.session(), nullptr);
}

TEST(Reopening, UnsavedChangesAreNotDroppedWithoutAskingAndTheOldImageGoes) {
  test::TempDir dir;
  fs::copy(test::SampleDir(), dir / "other", fs::copy_options::recursive);
  ui::MainWindow window;
  window.show();
  test::OpenSample(window);
  window.pose_view()->selectRow(2);
  window.ToggleSelectedPose();
  ASSERT_TRUE(window.dirty());
  const QString other = QString::fromStdString((dir / "other").string());
  {
    Answer cancel(QMessageBox::Cancel);
    EXPECT_FALSE(window.OpenDataset(other));
    EXPECT_EQ(cancel.answered, 1);
    EXPECT_TRUE(cancel.text.contains("unsaved")) << cancel.text.toStdString();
  }
  EXPECT_EQ(window.session()->dataset().root, test::SampleDir());
  EXPECT_TRUE(window.dirty());
  EXPECT_EQ(Cell(window, 2, ui::PoseTableModel::kStatus), "rejected");

  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  Answer discard(QMessageBox::Discard);
  ASSERT_TRUE(window.OpenDataset(other));
  EXPECT_EQ(discard.answered, 1);
  // While the new poses are detected, the image view says so instead of the last image.
  EXPECT_TRUE(window.image_tab()->label()->pixmap(Qt::ReturnByValue).isNull());
  EXPECT_TRUE(window.image_tab()->label()->text().contains("Detecting"))
      << window.image_tab()->label()->text().toStdString();
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_FALSE(window.dirty());
  EXPECT_EQ(window.session()->dataset().root, dir / "other");
  EXPECT_NE(Cell(window, 2, ui::PoseTableModel::kStatus), "rejected");
}

TEST(Reopening, ParametersStartFromTheDefaultsMarkChangesAndReset) {
  test::TempDir dir;
  fs::copy(test::SampleDir(), dir / "other", fs::copy_options::recursive);
  ui::MainWindow window;
  window.show();
  test::OpenSample(window);
  ui::ParametersPanel* panel = window.parameters();
  auto* layers = panel->findChild<QSpinBox*>("min_layers_on_hole");
  auto* reset = panel->findChild<QPushButton*>("resetParameters");
  ASSERT_TRUE(layers && reset);
  EXPECT_TRUE(panel->NonDefault().isEmpty());
  EXPECT_FALSE(reset->isEnabled());
  const int default_layers = layers->value();

  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  layers->setValue(default_layers + 1);  // detected again with it
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(panel->NonDefault(), QStringList{"Min. layers on the hole"});
  EXPECT_TRUE(layers->font().bold());
  EXPECT_TRUE(layers->toolTip().contains(QString::number(default_layers)))
      << layers->toolTip().toStdString();
  EXPECT_TRUE(reset->isEnabled());

  // Reset: one undoable edit back to the defaults.
  const int steps = window.undo_stack()->count();
  reset->click();
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(layers->value(), default_layers);
  EXPECT_FALSE(layers->font().bold());
  EXPECT_TRUE(panel->NonDefault().isEmpty());
  EXPECT_EQ(window.undo_stack()->count(), steps + 1);
  window.undo_stack()->undo();
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(layers->value(), default_layers + 1);

  // Another dataset starts from the defaults, and the log says the changed ones went.
  Answer discard(QMessageBox::Discard);  // the edits made the session unsaved
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString((dir / "other").string())));
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(layers->value(), default_layers);
  EXPECT_EQ(window.session()->options().lidar.min_layers_on_hole, default_layers);
  const QString log = window.findChild<QPlainTextEdit*>("log")->toPlainText();
  EXPECT_TRUE(log.contains("parameters back to their defaults")) << log.toStdString();
}

}  // namespace
}  // namespace ringcal
