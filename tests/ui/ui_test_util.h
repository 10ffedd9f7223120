// Helpers of the workbench tests: a tiny dataset, a table cell, the sample opened (and
// calibrated) with the waits that go with it.
#pragma once

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QString>
#include <filesystem>

#include "io/scan_io.h"
#include "main_window.h"
#include "pose_table_model.h"
#include "test_util.h"

namespace ringcal::test {

// Two poses whose images and scans are readable, without intrinsics.
inline void MakeDataset(const test::TempDir& dir) {
  Scan scan;
  scan.points = {{1, 2, 3, 0, 0}, {4, 5, 6, 0, 1}};
  for (const char* id : {"p01", "p02"}) {
    std::filesystem::copy_file(test::BadDir() / "images/good_reference.png",
                               dir / (std::string(id) + ".png"));
    ASSERT_TRUE(WriteScanPcd(scan, dir / (std::string(id) + ".pcd")).ok());
  }
}

// The sample dataset bundled with ringcal (resources/sample), as the workbench opens it.
inline std::filesystem::path SampleDir() {
  return std::filesystem::canonical(test::DataDir() / "../../resources/sample");
}

inline QString Cell(const ui::MainWindow& w, int row, int column) {
  return w.pose_model()->index(row, column).data().toString();
}

// Opens the sample and waits for its detections.
inline void OpenSample(ui::MainWindow& window) {
  QSignalSpy detected(&window, &ui::MainWindow::detectionFinished);
  ASSERT_TRUE(window.OpenSample());
  ASSERT_TRUE(detected.wait(20000));
}

// Opens the sample, calibrates it and waits for the result.
inline void OpenAndCalibrateSample(ui::MainWindow& window, QSignalSpy& done) {
  OpenSample(window);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(30000));
}

}  // namespace ringcal::test
