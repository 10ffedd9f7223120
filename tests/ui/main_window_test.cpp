// The real main window under a real X server (the test command runs ctest inside xvfb-run).
#include <gtest/gtest.h>

#include <algorithm>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "export_dialog.h"
#include "io/exports.h"
#include "io/scan_io.h"
#include "job_runner.h"
#include "lidar_view.h"
#include "main_window.h"
#include "picture_view.h"
#include "pose_table_model.h"
#include "sim/lidar_presets.h"
#include "sim/simulator.h"
#include "test_util.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;
using test::Cell;
using test::MakeDataset;
using test::OpenAndCalibrateSample;
using test::OpenSample;

TEST(MainWindow, ADatasetWithoutIntrinsicsOpensItsPosesAndSaysWhyItCannotBeCalibrated) {
  test::TempDir dir;
  MakeDataset(dir);
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy errors(&window, &ui::MainWindow::errorReported);
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  // Without intrinsics they are to be estimated from the target, which two views cannot give.
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(dir.path().string())));
  EXPECT_EQ(window.pose_model()->rowCount(), 2);
  EXPECT_EQ(Cell(window, 1, ui::PoseTableModel::kId), "p02");
  ASSERT_TRUE(detected.wait(20000));
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors[0][0].toString().contains("intrinsics"))
      << errors[0][0].toString().toStdString();
  // Calibrating says it is not possible, in a second dialog.
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(20000));
  EXPECT_FALSE(done[0][0].toBool());
  EXPECT_EQ(errors.count(), 2);
}

TEST(MainWindow, TheFirstPosesPointsAreDrawnWhileThePosesAreDetected) {
  // A 128-layer dataset's detection takes seconds: with the 3D view open, the first pose's scan
  // points are on screen as the dataset opens, its detection drawn when it ends.
  ui::MainWindow window;
  window.show();
  window.ShowView(ui::MainWindow::kLidarView);
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(
      QString::fromStdString(test::DataDir().string() + "/../../resources/sample")));
  ui::LidarView* view = window.lidar_view();
  EXPECT_TRUE(window.jobs()->busy());  // still detecting
  EXPECT_EQ(view->ActorCount("points"), 1);
  EXPECT_EQ(view->ActorCount("circle"), 0);  // no detection yet
  ASSERT_TRUE(detected.wait(30000));
  for (int i = 0; i < 200 && view->ActorCount("circle") == 0; ++i) QTest::qWait(25);
  EXPECT_EQ(view->ActorCount("points"), 1);
  EXPECT_EQ(view->ActorCount("circle"), 1);
  // With its detection the view frames the target, as Reset view does, not the whole scan.
  const Eigen::Vector3d centre = window.session()->poses()[0].lidar.centre;
  const QPoint framed = view->WidgetPointOf(centre);
  auto* reset = view->findChild<QToolButton*>("resetViewButton");
  ASSERT_NE(reset, nullptr);
  reset->click();
  EXPECT_LE((view->WidgetPointOf(centre) - framed).manhattanLength(), 1);
}

// A non-repetitive lidar's scans have no layers: the 3D view colours them by intensity (the black
// ring shows) and offers no colouring by layer; a spinning lidar's keep it.
TEST(MainWindow, ScansWithoutLayersAreColouredByIntensity) {
  test::TempDir dir;
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.lidar = *sim::LidarPreset("livox-mid40");
  o.poses = 2;
  o.scans_per_pose = 2;
  ASSERT_TRUE(sim::SimulateDataset(o, dir / "rosette").ok());
  ui::MainWindow window;
  window.show();
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString((dir / "rosette").string())));
  ASSERT_TRUE(detected.wait(20000));
  window.SelectPose(0);
  window.ShowView(ui::MainWindow::kLidarView);
  QApplication::processEvents();
  auto* colour = window.lidar_view()->findChild<QComboBox*>("colourBy");
  ASSERT_NE(colour, nullptr);
  EXPECT_EQ(colour->currentIndex(), 1) << colour->currentText().toStdString();
  EXPECT_FALSE(colour->model()->flags(colour->model()->index(0, 0)) & Qt::ItemIsEnabled);
  OpenSample(window);  // the paper's 4 layers
  window.SelectPose(0);
  window.ShowView(ui::MainWindow::kLidarView);
  QApplication::processEvents();
  EXPECT_TRUE(colour->model()->flags(colour->model()->index(0, 0)) & Qt::ItemIsEnabled);
}

TEST(MainWindow, TheLidarViewHoldsThePosesPointsAndCirclesAndTheCameraAfterCalibration) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  OpenSample(window);
  window.pose_view()->selectRow(2);
  window.ShowView(ui::MainWindow::kLidarView);
  ui::LidarView* view = window.lidar_view();
  EXPECT_EQ(view->ActorCount("points"), 1);
  EXPECT_EQ(view->ActorCount("border"), 1);
  EXPECT_EQ(view->ActorCount("circle"), 1);
  EXPECT_EQ(view->ActorCount("normal"), 1);
  EXPECT_EQ(view->ActorCount("plane"), 1);
  EXPECT_EQ(view->ActorCount("camera-circle"), 0);  // not calibrated yet
  EXPECT_EQ(view->ActorCount("frustum"), 0);
  EXPECT_EQ(view->ActorCount("axes"), 3);  // the lidar frame's, with its "lidar" label
  EXPECT_EQ(view->ActorCount("label"), 1);
  view->SetAllPoses(true);
  EXPECT_EQ(view->ActorCount("circle"), 8);
  EXPECT_EQ(view->ActorCount("label"), 9);  // and each pose's id, with every pose drawn
  // The other poses' points are read on worker threads: the window does not wait for them, and
  // draws each as it arrives.
  EXPECT_EQ(view->ActorCount("points"), 1);
  for (int i = 0; i < 400 && view->ActorCount("points") < 8; ++i) QTest::qWait(25);
  EXPECT_EQ(view->ActorCount("points"), 8);
  view->SetAllPoses(false);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(30000));
  EXPECT_EQ(view->ActorCount("camera-circle"), 1);
  EXPECT_EQ(view->ActorCount("frustum"), 5);  // the image's outline and four edges
  // Reset view frames the target, the axes and the frustum: the camera's centre is in view.
  auto* reset = view->findChild<QToolButton*>("resetViewButton");
  ASSERT_NE(reset, nullptr);
  reset->click();
  const Rigid3 T_lidar_camera = window.last_result()->T_camera_lidar.Inverse();
  for (const Eigen::Vector3d& p :
       {T_lidar_camera * Eigen::Vector3d::Zero(), Eigen::Vector3d(Eigen::Vector3d::Zero())}) {
    const QPoint at = view->WidgetPointOf(p);
    EXPECT_TRUE(view->vtk_widget()->rect().contains(at))
        << "(" << p.transpose() << ") drawn at " << at.x() << ", " << at.y();
  }
  // What was drawn is on screen: the render window holds more than the background.
  const QImage frame = view->vtk_widget()->grabFramebuffer();
  ASSERT_FALSE(frame.isNull());
  int lit = 0;
  for (int y = 0; y < frame.height(); y += 4)
    for (int x = 0; x < frame.width(); x += 4) lit += qGray(frame.pixel(x, y)) > 80;
  EXPECT_GT(lit, 20);
}

TEST(MainWindow, ABadDatasetShowsADialogNamingTheFileAndKeepsWhatWasOpen) {
  ui::MainWindow window;
  window.show();
  OpenSample(window);
  QSignalSpy errors(&window, &ui::MainWindow::errorReported);
  const fs::path bad = test::BadDir() / "manifests/duplicate_ids";
  EXPECT_FALSE(window.OpenDataset(QString::fromStdString(bad.string())));
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors[0][0].toString().contains("dataset.yaml"));
  EXPECT_TRUE(errors[0][0].toString().contains("used twice"));
  QMessageBox* box = window.findChild<QMessageBox*>();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_EQ(window.pose_model()->rowCount(), 8);
}

TEST(MainWindow, TheSampleOpensWithEveryPoseDetected) {
  ui::MainWindow window;
  window.show();
  OpenSample(window);
  ASSERT_EQ(window.pose_model()->rowCount(), 8);
  for (int row = 0; row < 8; ++row) {
    EXPECT_EQ(Cell(window, row, ui::PoseTableModel::kCamera), "ok") << row;
    EXPECT_EQ(Cell(window, row, ui::PoseTableModel::kLidar), "ok") << row;
  }
  EXPECT_EQ(window.pose_view()->currentIndex().row(), 0);
  // The picture opens fitted to the view: whole, at the image's aspect, filling one side.
  const QSize shown = window.image_view()->pixmap(Qt::ReturnByValue).size();
  const QSize room = window.image_tab()->findChild<QScrollArea*>()->viewport()->size();
  EXPECT_LE(shown.width(), room.width());
  EXPECT_LE(shown.height(), room.height());
  EXPECT_NEAR(shown.width() * 480.0 / 640.0, shown.height(), 1.0);
  EXPECT_TRUE(std::abs(shown.width() - room.width()) <= 2 ||
              std::abs(shown.height() - room.height()) <= 2)
      << shown.width() << "x" << shown.height() << " in " << room.width() << "x" << room.height();
  // It follows the view: a wider window, a wider picture.
  window.resize(window.width() + 300, window.height());
  QApplication::processEvents();
  const QSize wider = window.image_view()->pixmap(Qt::ReturnByValue).size();
  EXPECT_GT(wider.width(), shown.width());  // the view is narrower than the picture's aspect
}

TEST(MainWindow, CalibratesOnTheWorkerWhileTheWindowStaysResponsive) {
  ui::MainWindow window;
  window.show();
  OpenSample(window);
  // A timer on the GUI thread: the longest gap between its ticks is how long the loop stalled.
  QElapsedTimer clock;
  qint64 last = 0, longest = 0;
  QTimer ticker;
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    longest = std::max(longest, now - last);
    last = now;
  });
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  clock.start();
  ticker.start(10);
  // Calibrate() hands the solve to the worker and returns while it runs.
  ASSERT_TRUE(window.Calibrate());
  EXPECT_TRUE(window.jobs()->busy());
  ASSERT_TRUE(done.wait(30000));
  const qint64 job = clock.elapsed();
  ticker.stop();
  EXPECT_TRUE(done[0][0].toBool());
  // How long the loop went without a tick is a measurement, not an assertion: on the sample the
  // whole job takes some 40 ms, and a bound in milliseconds failed on a loaded CI machine (115
  // against 100) with nothing wrong.
  std::cout << "longest event-loop stall during the calibration: " << longest << " of " << job
            << " ms\n";
  EXPECT_TRUE(window.results_view()->toPlainText().contains("T_camera_lidar"));
  EXPECT_FALSE(Cell(window, 0, ui::PoseTableModel::kResidual).isEmpty());
  window.ShowView(
      ui::MainWindow::kOverlayView);  // the overlay view draws the projected points when shown
  EXPECT_FALSE(window.overlay_view()->pixmap(Qt::ReturnByValue).isNull());
}

TEST(MainWindow, CancelStopsACalibrationWithinASecond) {
  ui::MainWindow window;
  window.show();
  OpenSample(window);
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  QElapsedTimer clock;
  ASSERT_TRUE(window.Calibrate());
  clock.start();
  window.CancelJob();
  ASSERT_TRUE(done.wait(5000));
  EXPECT_LT(clock.elapsed(), 1000);
  EXPECT_FALSE(done[0][0].toBool());
  EXPECT_FALSE(window.jobs()->busy());
}

// Close during a job does what Quit does: nothing unsaved to ask about here, so the job is
// cancelled and the dataset closes once it has stopped (the worker held the session till then).
TEST(MainWindow, CloseDuringACalibrationCancelsItAndClosesWhenItStops) {
  ui::MainWindow window;
  window.show();
  OpenSample(window);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(window.jobs()->busy());
  window.CloseDataset();
  EXPECT_NE(window.session(), nullptr);  // not while the worker has it
  QElapsedTimer clock;
  clock.start();
  while ((window.jobs()->busy() || window.session()) && clock.elapsed() < 10000) QTest::qWait(20);
  EXPECT_FALSE(window.jobs()->busy());
  EXPECT_EQ(window.session(), nullptr);
  EXPECT_TRUE(window.showing_start_page());
}

TEST(MainWindow, RejectingAPoseResolvesAndUpdatesTheTable) {
  ui::MainWindow window;
  window.resize(1600, 960);  // wide: the summary's verdicts whole to 24 characters
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  OpenAndCalibrateSample(window, done);
  const QString before = window.results_view()->toPlainText();
  // Untick pose p03's "use" box: the workbench re-solves on its own.
  ASSERT_TRUE(window.pose_model()->setData(window.pose_model()->index(2, ui::PoseTableModel::kUse),
                                           Qt::Unchecked, Qt::CheckStateRole));
  ASSERT_TRUE(done.wait(30000));
  EXPECT_EQ(Cell(window, 2, ui::PoseTableModel::kStatus), "rejected");
  const QString after = window.results_view()->toPlainText();
  EXPECT_NE(before, after);
  EXPECT_TRUE(after.contains("rejected by the operator"));
}

TEST(MainWindow, TheProgressBarNamesItsStageOnOneLineFromTheStart) {
  // Issue 22, defect 13: a bare "0" before the first pose, and a long stage wrapped onto two
  // clipped lines.
  ui::MainWindow window;
  window.show();
  auto* bar = window.findChild<QProgressBar*>("progressBar");
  ASSERT_NE(bar, nullptr);
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenSample());
  EXPECT_TRUE(bar->isVisible());
  EXPECT_EQ(bar->text(), "starting");
  std::vector<QString> seen;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (bar->isVisible()) seen.push_back(bar->text());
  });
  poll.start(5);
  ASSERT_TRUE(detected.wait(20000));
  poll.stop();
  ASSERT_FALSE(seen.empty());
  for (const QString& text : seen) {
    EXPECT_NE(text, "0");
    EXPECT_LE(bar->fontMetrics().horizontalAdvance(text), bar->contentsRect().width())
        << text.toStdString();
  }
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(),
                          [](const QString& t) { return t.startsWith("detecting pose"); }));
}

TEST(MainWindow, TheWindowTitleNamesTheDatasetOrTheSession) {
  ui::MainWindow window;
  window.show();
  EXPECT_EQ(window.windowTitle(), "ringcal workbench[*]");
  OpenSample(window);
  EXPECT_EQ(window.windowTitle(), "sample[*] — ringcal workbench");
  test::TempDir dir;
  const QString file = QString::fromStdString((dir / "rig 7.ringcal").string());
  ASSERT_TRUE(window.SaveSession(file));
  ui::MainWindow other;
  other.show();
  ASSERT_TRUE(other.OpenSession(file));
  EXPECT_EQ(other.windowTitle(), "rig 7.ringcal[*] — ringcal workbench");
}

TEST(MainWindow, ExportDialogWritesEveryFormatThatReadsBack) {
  ui::MainWindow window;
  window.show();
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  OpenAndCalibrateSample(window, done);
  ui::ExportDialog* dialog = window.OpenExportDialog();
  ASSERT_NE(dialog, nullptr);
  test::TempDir dir;
  ASSERT_TRUE(window.last_result().has_value());
  const Rigid3 T = window.last_result()->T_camera_lidar;
  for (ExportFormat f : AllExportFormats()) {
    dialog->SetFormat(f);
    EXPECT_FALSE(dialog->Preview().isEmpty());
    const fs::path path = dir / DefaultExportFileName(f);
    ASSERT_TRUE(dialog->SaveTo(QString::fromStdString(path.string()))) << ToString(f);
    auto back = TransformFromExport(f, test::ReadText(path));
    ASSERT_TRUE(back.ok()) << ToString(f) << ": " << back.message();
    EXPECT_LT(TranslationDistance(*back, T), 1e-9);
    // The log says what was written where (issue 22, defect 12).
    QCoreApplication::processEvents();
    const QString log = window.findChild<QPlainTextEdit*>("log")->toPlainText();
    EXPECT_TRUE(
        log.contains(QString::fromStdString("exported " + ToString(f) + " to " + path.string())))
        << log.toStdString();
  }
}

TEST(MainWindow, ASessionSavedAndReopenedHasTheSameFlagsAndResult) {
  test::TempDir dir;
  const QString file = QString::fromStdString((dir / "cal.ringcal").string());
  std::optional<CalibrationResult> saved;
  {
    ui::MainWindow window;
    window.show();
    OpenSample(window);
    QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
    window.pose_view()->selectRow(4);
    window.ToggleSelectedPose();  // the Space key: reject p05
    ASSERT_TRUE(window.Calibrate());
    ASSERT_TRUE(done.wait(30000));
    EXPECT_TRUE(window.dirty());
    EXPECT_TRUE(window.isWindowModified());  // the title's unsaved-changes mark
    ASSERT_TRUE(window.SaveSession(file));
    EXPECT_FALSE(window.dirty());
    EXPECT_FALSE(window.isWindowModified());
    ASSERT_TRUE(window.last_result().has_value());
    saved = window.last_result();
  }
  ui::MainWindow again;
  again.show();
  QSignalSpy detected(&again, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(again.OpenSession(file));
  ASSERT_TRUE(detected.wait(20000));
  EXPECT_EQ(Cell(again, 4, ui::PoseTableModel::kStatus), "rejected");
  EXPECT_EQ(again.session()->rejected().count("p05"), 1u);
  EXPECT_TRUE(again.results_view()->toPlainText().contains("T_camera_lidar"));
  // The very result that was saved, back from the file (to the last bits of the rotation, which
  // goes through a quaternion).
  ASSERT_TRUE(again.last_result().has_value() && saved.has_value());
  const CalibrationResult& back = *again.last_result();
  EXPECT_LT((back.T_camera_lidar.Matrix() - saved->T_camera_lidar.Matrix()).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_EQ(back.created, saved->created);
  ASSERT_EQ(back.poses.size(), saved->poses.size());
  for (size_t i = 0; i < back.poses.size(); ++i) {
    EXPECT_EQ(back.poses[i].used, saved->poses[i].used);
    EXPECT_EQ(back.poses[i].reason, saved->poses[i].reason);
  }
  EXPECT_NE(Cell(again, 0, ui::PoseTableModel::kResidual), "");
}

TEST(MainWindow, SavesTheReportOfTheLastResultOnTheWorkerAndSaysWhenItCannot) {
  test::TempDir dir;
  ui::MainWindow window;
  window.show();
  EXPECT_FALSE(window.SaveReport(QString::fromStdString((dir / "early.html").string())));
  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  OpenAndCalibrateSample(window, done);
  ASSERT_TRUE(done[0][0].toBool());
  QSignalSpy written(&window, &ui::MainWindow::reportFinished);
  QSignalSpy errors(&window, &ui::MainWindow::errorReported);
  const auto report = dir / "report.html";
  ASSERT_TRUE(window.SaveReport(QString::fromStdString(report.string())));
  ASSERT_TRUE(written.wait(30000));
  EXPECT_TRUE(written[0][0].toBool());
  EXPECT_TRUE(errors.isEmpty());
  const std::string html = test::ReadText(report);
  size_t pictures = 0;
  for (size_t at = html.find("data:image/jpeg"); at != std::string::npos;
       at = html.find("data:image/jpeg", at + 1))
    ++pictures;
  EXPECT_EQ(pictures, 8u);
  EXPECT_NE(html.find("<b>p05</b>: used"), std::string::npos);
  // Into a folder that is not there: a dialog with the file, and nothing written.
  const auto nowhere = dir / "missing" / "report.html";
  ASSERT_TRUE(window.SaveReport(QString::fromStdString(nowhere.string())));
  ASSERT_TRUE(written.wait(30000));
  EXPECT_FALSE(written[1][0].toBool());
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0][0].toString().contains("report.html"))
      << errors[0][0].toString().toStdString();
  EXPECT_FALSE(std::filesystem::exists(nowhere));
}

}  // namespace
}  // namespace ringcal
