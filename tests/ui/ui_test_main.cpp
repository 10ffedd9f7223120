// The workbench tests' main: a QApplication on the real X server (the test command runs ctest
// inside xvfb-run), VTK's surface format set before it.
#include <gtest/gtest.h>

#include <QApplication>
#include <cstdlib>

#include "lidar_view.h"
#include "test_util.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (CTest's discovery at build time) needs no display.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  // The workbench's settings (layout, recent files) go to a folder of this run, not the user's.
  static ringcal::test::TempDir config;
  setenv("XDG_CONFIG_HOME", config.path().c_str(), 1);
  ringcal::ui::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
