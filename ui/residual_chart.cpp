#include "residual_chart.h"

#include <QPainter>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "common/axis_ticks.h"

namespace ringcal::ui {

namespace {
constexpr int kRow = 18, kTop = 22, kLabel = 56, kRight = 16;
// Ticks on the residual axis: at most this many steps.
constexpr int kTicks = 4;
}  // namespace

ResidualChart::ResidualChart(QWidget* parent) : QWidget(parent) {
  setObjectName("residualChart");
  setMinimumHeight(60);
}

void ResidualChart::SetBars(std::vector<ResidualBar> bars) {
  bars_ = std::move(bars);
  setMinimumHeight(sizeHint().height());  // every pose's bar and the axis; its pane scrolls
  updateGeometry();
  update();
}

QSize ResidualChart::sizeHint() const {
  return {360, kTop + kRow * static_cast<int>(std::max<size_t>(bars_.size(), 2)) + 24};
}

QString ResidualChart::Title() const {
  // The longest that fits over the bars (or, narrower still, over the ids too): the chart stands
  // beside the summary on a narrow window.
  const QString titles[] = {tr("residual, mm (bar) · leave-one-out shift, mm (orange)"),
                            tr("residual (bar) · leave-one-out (orange), mm"),
                            tr("residual · leave-one-out, mm"), tr("residual, LOO [mm]")};
  for (const int room : {width() - kLabel, width() - 4})
    for (const QString& t : titles)
      if (fontMetrics().horizontalAdvance(t) <= room) return t;
  return titles[std::size(titles) - 1];
}

bool ResidualChart::TitleFits() const {
  return fontMetrics().horizontalAdvance(Title()) <= width() - 4;
}

void ResidualChart::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setRenderHint(QPainter::Antialiasing);
  if (bars_.empty()) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect(), Qt::AlignCenter, tr("Per-pose residuals appear after a calibration"));
    return;
  }
  // The scale is the used poses' (all poses' when none is used): a pose left out with a residual
  // of metres would otherwise shrink the used ones' millimetres to nothing. Bars past the scale
  // run to its end and carry their value.
  const bool any_used =
      std::any_of(bars_.begin(), bars_.end(), [](const ResidualBar& b) { return b.used; });
  double top = 1e-3;
  for (const ResidualBar& b : bars_)
    if (b.used || !any_used) top = std::max({top, b.residual_mm, b.loo_mm});
  const double step = AxisTickStep(top, kTicks);
  top = step * std::ceil(top / step);
  const int width = std::max(40, this->width() - kLabel - kRight);
  auto x = [&](double mm) { return kLabel + static_cast<int>(width * std::min(mm, top) / top); };
  p.setPen(palette().color(QPalette::Text));
  const QString title = Title();
  const int title_x = fontMetrics().horizontalAdvance(title) <= this->width() - kLabel ? kLabel : 2;
  p.drawText(QRect(title_x, 2, this->width() - title_x - 2, kTop - 4),
             Qt::AlignLeft | Qt::AlignVCenter, title);
  const int bottom = kTop + kRow * static_cast<int>(bars_.size());
  for (double t = 0; t <= top + 1e-9; t += step) {
    p.setPen(QPen(palette().color(QPalette::Mid), 1, Qt::DotLine));
    p.drawLine(x(t), kTop, x(t), bottom);
    p.setPen(palette().color(QPalette::Text));
    // The last label ends at the widget's edge rather than centred past it.
    const bool last = t + step > top + 1e-9;
    const QRect label =
        last ? QRect(this->width() - 62, bottom + 2, 60, 16) : QRect(x(t) - 30, bottom + 2, 60, 16);
    p.drawText(label, last ? Qt::AlignRight | Qt::AlignVCenter : Qt::AlignCenter,
               QString::number(t, 'g', 3));
  }
  for (size_t i = 0; i < bars_.size(); ++i) {
    const ResidualBar& b = bars_[i];
    const int y = kTop + kRow * static_cast<int>(i);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRect(2, y, kLabel - 6, kRow), Qt::AlignRight | Qt::AlignVCenter, b.id);
    const QColor fill = b.used ? QColor(49, 130, 189) : QColor(170, 170, 170);
    p.fillRect(QRect(kLabel, y + 3, x(b.residual_mm) - kLabel, kRow - 6), fill);
    if (b.residual_mm > top) {  // off the scale: its value at the bar's end
      p.setPen(palette().color(QPalette::Base));
      p.drawText(QRect(kLabel, y, x(top) - kLabel - 4, kRow), Qt::AlignRight | Qt::AlignVCenter,
                 tr("%1 mm ▸").arg(b.residual_mm, 0, 'f', 0));
    }
    if (b.loo_mm > 0) {
      const int lx = x(b.loo_mm), cy = y + kRow / 2;
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(253, 141, 60));
      p.drawPolygon(QPolygon({{lx, cy - 6}, {lx + 5, cy}, {lx, cy + 6}, {lx - 5, cy}}));
    }
  }
}

}  // namespace ringcal::ui
