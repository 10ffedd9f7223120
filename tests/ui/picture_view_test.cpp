// The image tab's picture view: Ctrl + wheel zooms about the point under the cursor (issue 22,
// defect 8: it jumped to the picture's top-left).
#include <gtest/gtest.h>

#include <QApplication>
#include <QScrollArea>
#include <QTest>
#include <QWheelEvent>

#include "picture_view.h"

namespace ringcal {
namespace {

void CtrlWheel(ui::PictureView& view, const QPoint& at, int steps) {
  QWheelEvent wheel(QPointF(at), QPointF(view.viewport()->mapToGlobal(at)), QPoint(),
                    QPoint(0, 120 * steps), Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase,
                    false);
  QApplication::sendEvent(view.viewport(), &wheel);
}

TEST(PictureView, CtrlWheelKeepsThePointUnderTheCursor) {
  QImage picture(640, 480, QImage::Format_RGB32);
  picture.fill(Qt::gray);
  ui::PictureView view("picture", "nothing yet");
  view.resize(420, 340);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.SetPicture(picture);
  view.SetZoom(1.0);
  QApplication::processEvents();
  // Points away from the top-left, in and out through the box's steps (100 -> 150 -> 200 -> 300
  // -> 200 %), the view's layout settling between the steps as it does between wheel turns.
  for (const QPoint& at : {QPoint(300, 200), QPoint(60, 250), QPoint(200, 40)}) {
    view.SetZoom(1.0);
    QApplication::processEvents();
    for (int step : {1, 1, 1, -1}) {
      const QPointF before = view.ToPicture(at);
      const double zoom = view.zoom();
      CtrlWheel(view, at, step);
      QApplication::processEvents();
      ASSERT_NE(view.zoom(), zoom);
      const QPointF after = view.ToPicture(at);
      // To a screen pixel of the new zoom, where the picture is larger than the view; a picture
      // smaller than the view is centred in it instead.
      EXPECT_LT((after - before).manhattanLength(), 2.0 / view.zoom() + 1e-9)
          << "at (" << at.x() << ", " << at.y() << ") zoom " << view.zoom() << ": (" << before.x()
          << ", " << before.y() << ") -> (" << after.x() << ", " << after.y() << ")";
    }
  }
}

}  // namespace
}  // namespace ringcal
