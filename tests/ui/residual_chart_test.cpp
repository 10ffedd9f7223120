// The residual chart (issue 22, defect 9): the used poses' millimetres stay readable beside a pose
// left out with a residual of metres, and the axis's last label is not cut off.
#include <gtest/gtest.h>

#include <QImage>

#include "residual_chart.h"

namespace ringcal {
namespace {

// Pixels of the used bars' blue in the chart's row `row`.
int BluePixels(const QImage& image, int row) {
  const int y = 22 + 18 * row + 9;  // the chart's top margin and row height, mid-row
  int n = 0;
  for (int x = 0; x < image.width(); ++x) {
    const QColor c = image.pixelColor(x, y);
    n += c.red() == 49 && c.green() == 130 && c.blue() == 189;
  }
  return n;
}

TEST(ResidualChart, UsedPosesKeepTheirScaleBesideAPoseLeftOutByMetres) {
  ui::ResidualChart chart;
  chart.resize(360, 140);
  chart.SetBars({{"p01", 0.4, 0.2, true},
                 {"p02", 3.0, 0.5, true},
                 {"p03", 3000.0, 0, false},
                 {"p04", 1.2, 0.3, true}});
  const QImage image = chart.grab().toImage();
  // On a 0-3000 mm axis 0.4 mm is no pixel; on the used poses' axis it is a bar.
  EXPECT_GE(BluePixels(image, 0), 20);
  EXPECT_GE(BluePixels(image, 1), 200);
  EXPECT_GE(BluePixels(image, 3), 60);
  // The last tick's label ends inside the widget: its rightmost text pixel is not on the edge.
  int rightmost = 0;
  const int axis_y = 22 + 18 * 4 + 10;
  for (int y = axis_y - 6; y < axis_y + 8 && y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixelColor(x, y).lightness() < 100) rightmost = std::max(rightmost, x);
  EXPECT_GT(rightmost, image.width() - 40);
  EXPECT_LT(rightmost, image.width() - 1);
}

}  // namespace
}  // namespace ringcal
