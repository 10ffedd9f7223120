// The real main window under a real X server (the test command runs ctest inside xvfb-run).
#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <filesystem>

#include "io/scan_io.h"
#include "main_window.h"
#include "pose_table_model.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

// Two poses whose images and scans are readable.
void MakeDataset(const test::TempDir& dir) {
  Scan scan;
  scan.points = {{1, 2, 3, 0, 0}, {4, 5, 6, 0, 1}};
  for (const char* id : {"p01", "p02"}) {
    fs::copy_file(test::BadDir() / "images/good_reference.png", dir / (std::string(id) + ".png"));
    ASSERT_TRUE(WriteScanPcd(scan, dir / (std::string(id) + ".pcd")).ok());
  }
}

TEST(MainWindow, OpeningADatasetFillsThePoseTableAndShowsTheFirstImage) {
  test::TempDir dir;
  MakeDataset(dir);
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(dir.path().string())));
  EXPECT_EQ(window.pose_model()->rowCount(), 2);
  EXPECT_EQ(window.pose_model()->index(1, ui::PoseTableModel::kId).data().toString(), "p02");
  EXPECT_EQ(window.pose_view()->currentIndex().row(), 0);
  const QPixmap shown = window.image_view()->pixmap(Qt::ReturnByValue);
  EXPECT_EQ(shown.width(), 64);
  EXPECT_EQ(shown.height(), 48);
}

TEST(MainWindow, ABadDatasetShowsADialogNamingTheFileAndKeepsWhatWasOpen) {
  test::TempDir dir;
  MakeDataset(dir);
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(window.OpenDataset(QString::fromStdString(dir.path().string())));
  QSignalSpy errors(&window, &ui::MainWindow::errorReported);
  const fs::path bad = test::BadDir() / "manifests/duplicate_ids";
  EXPECT_FALSE(window.OpenDataset(QString::fromStdString(bad.string())));
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors[0][0].toString().contains("dataset.yaml"));
  EXPECT_TRUE(errors[0][0].toString().contains("used twice"));
  QMessageBox* box = window.findChild<QMessageBox*>();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_EQ(window.pose_model()->rowCount(), 2);
}

TEST(MainWindow, OpensTheBundledSampleData) {
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(window.OpenSample());
  EXPECT_EQ(window.pose_model()->rowCount(), 8);
  EXPECT_EQ(window.image_view()->pixmap(Qt::ReturnByValue).width(), 640);
}

}  // namespace
}  // namespace ringcal

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (CTest's discovery at build time) needs no display.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
