// The results panel's bar chart: each pose's residual after calibration (a bar; grey when the
// pose was not used) and how far the result moves without it (leave-one-out, an orange mark), on
// one millimetre scale, the used poses', so the poses that pull the result stand out (a pose left
// out past it runs to the end with its value written).
#pragma once

#include <QString>
#include <QWidget>
#include <vector>

namespace ringcal::ui {

struct ResidualBar {
  QString id;
  double residual_mm = 0;
  double loo_mm = 0;  // 0 = not computed
  bool used = true;
};

class ResidualChart : public QWidget {
  Q_OBJECT

 public:
  explicit ResidualChart(QWidget* parent = nullptr);
  void SetBars(std::vector<ResidualBar> bars);
  const std::vector<ResidualBar>& bars() const { return bars_; }
  QSize sizeHint() const override;
  QString Title() const;   // the title drawn: the longest of its wordings that fits
  bool TitleFits() const;  // false when even the shortest is cut

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<ResidualBar> bars_;
};

}  // namespace ringcal::ui
