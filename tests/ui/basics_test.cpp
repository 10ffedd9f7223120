// Issue 22's missing basics: the keyboard from anywhere in the window, Close, the recent-files
// menu, Help, Export only with a result, the pose's residual on its picture, and the "what
// next" line over the results.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QTimer>

#include "main_window.h"
#include "picture_view.h"
#include "ui_test_util.h"

namespace ringcal {
namespace {

QAction* Named(ui::MainWindow& window, const char* name) {
  return window.findChild<QAction*>(name);
}

TEST(Basics, KeyboardCloseRecentHelpExportAndWhatNext) {
  ui::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QApplication::setActiveWindow(&window);
  EXPECT_TRUE(window.guidance()->text().contains("Open a dataset"));
  test::OpenSample(window);
  QAction* export_action = Named(window, "exportAction");
  ASSERT_NE(export_action, nullptr);
  EXPECT_FALSE(export_action->isEnabled());  // nothing to export yet
  EXPECT_TRUE(window.guidance()->text().contains("8 of 8 poses usable"))
      << window.guidance()->text().toStdString();

  // Next and previous pose with the focus on the picture, not in the table.
  window.SelectPose(0);
  window.image_tab()->setFocus();
  QTest::keyClick(window.image_tab(), Qt::Key_Down, Qt::AltModifier);
  EXPECT_EQ(window.CurrentPose(), 1);
  QTest::keyClick(window.image_tab(), Qt::Key_F8);
  EXPECT_EQ(window.CurrentPose(), 2);
  QTest::keyClick(window.image_tab(), Qt::Key_Up, Qt::AltModifier);
  EXPECT_EQ(window.CurrentPose(), 1);

  QSignalSpy done(&window, &ui::MainWindow::calibrationFinished);
  ASSERT_TRUE(window.Calibrate());
  ASSERT_TRUE(done.wait(30000));
  EXPECT_TRUE(export_action->isEnabled());
  // The pose's residual on its picture.
  const QString caption = window.image_tab()->caption();
  EXPECT_TRUE(caption.startsWith("p02 · residual ") && caption.endsWith(" mm"))
      << caption.toStdString();
  EXPECT_TRUE(window.guidance()->text().contains("Calibrated from 8 poses"))
      << window.guidance()->text().toStdString();
  EXPECT_TRUE(window.guidance()->text().contains("export"))
      << window.guidance()->text().toStdString();

  // The recent menu lists the sample; Help has both entries and How to shows its page.
  auto* recent = window.findChild<QMenu*>("recentMenu");
  ASSERT_NE(recent, nullptr);
  emit recent->aboutToShow();
  bool listed = false;
  for (QAction* a : recent->actions()) listed |= a->text().endsWith("resources/sample");
  EXPECT_TRUE(listed);
  QStringList help;
  for (QAction* menu : window.menuBar()->actions())
    if (menu->text() == "&Help")
      for (QAction* a : menu->menu()->actions()) help << a->text();
  EXPECT_EQ(help, (QStringList{"&How to calibrate", "&About ringcal"}));
  for (QAction* menu : window.menuBar()->actions())
    if (menu->text() == "&Help") menu->menu()->actions()[0]->trigger();
  auto* how = window.findChild<QMessageBox*>("howTo");
  ASSERT_NE(how, nullptr);
  EXPECT_TRUE(how->text().contains("Export"));
  how->close();

  // Ctrl+W: the unsaved result is asked about first (Discard here), then the start page.
  QTimer::singleShot(50, [] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
      box->button(QMessageBox::Discard)->click();
  });
  QTest::keyClick(&window, Qt::Key_W, Qt::ControlModifier);
  EXPECT_TRUE(window.showing_start_page());
  EXPECT_EQ(window.session(), nullptr);
  EXPECT_FALSE(export_action->isEnabled());
  EXPECT_EQ(window.windowTitle().toStdString(), "ringcal workbench[*]");
}

}  // namespace
}  // namespace ringcal
