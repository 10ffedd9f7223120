// A table header whose sections are sized to their titles without the room Qt keeps in each of
// them for a sort arrow: only the sorted column keeps it. With six columns that room alone is
// wider than a column, and it is what kept the pose table from fitting a third of a 1280 px
// window.
#pragma once

#include <QHeaderView>
#include <QStyle>

namespace ringcal::ui {

class CompactHeader : public QHeaderView {
 public:
  // Clickable, as a table view's own header is (a header set on a view is not made so): a click
  // sorts by that column.
  explicit CompactHeader(QWidget* parent = nullptr) : QHeaderView(Qt::Horizontal, parent) {
    setSectionsClickable(true);
  }

 protected:
  QSize sectionSizeFromContents(int section) const override {
    QSize size = QHeaderView::sectionSizeFromContents(section);
    // QHeaderView adds the section's height and a header margin for the arrow.
    if (isSortIndicatorShown() && section != sortIndicatorSection())
      size.rwidth() -= size.height() + style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, this);
    return size;
  }
};

}  // namespace ringcal::ui
