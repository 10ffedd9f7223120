#include "picture_view.h"

#include <QComboBox>
#include <QLabel>
#include <QMouseEvent>
#include <QPixmap>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>

namespace ringcal::ui {

PictureView::PictureView(const QString& name, const QString& placeholder, QWidget* parent)
    : QWidget(parent) {
  label_ = new QLabel(placeholder);
  label_->setObjectName(name);
  label_->setAlignment(Qt::AlignCenter);
  scroll_ = new QScrollArea;
  scroll_->setWidget(label_);
  scroll_->setWidgetResizable(true);
  scroll_->setAlignment(Qt::AlignCenter);
  scroll_->viewport()->installEventFilter(this);
  zoom_box_ = new QComboBox;
  for (int percent : {25, 50, 100, 150, 200, 300, 400, 800})
    zoom_box_->addItem(QString("%1 %").arg(percent), percent / 100.0);
  zoom_box_->setCurrentIndex(2);
  controls_ = new QToolBar;
  controls_->setMovable(false);
  auto* spacer = new QWidget;
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  spacer_ = controls_->addWidget(spacer);
  controls_->addSeparator();
  controls_->addWidget(new QLabel(tr("Zoom") + " "));
  controls_->addWidget(zoom_box_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 2, 0, 0);
  layout->addWidget(controls_);
  layout->addWidget(scroll_, 1);
  connect(zoom_box_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { SetZoom(zoom_box_->currentData().toDouble()); });
}

void PictureView::AddControl(QWidget* control) {
  controls_->insertWidget(spacer_, control);
}

void PictureView::SetPicture(const QImage& picture) {
  picture_ = picture;
  Show();
}

void PictureView::SetPlaceholder(const QString& text) {
  picture_ = {};
  label_->setPixmap({});
  label_->setText(text);
}

void PictureView::SetZoom(double zoom) {
  zoom_ = std::clamp(zoom, 0.1, 16.0);
  const int i = zoom_box_->findData(zoom_);
  if (i >= 0 && i != zoom_box_->currentIndex()) zoom_box_->setCurrentIndex(i);
  Show();
}

void PictureView::Show() {
  if (picture_.isNull()) {
    label_->setPixmap({});
    return;
  }
  const QSize size = picture_.size() * zoom_;
  label_->setPixmap(QPixmap::fromImage(
      zoom_ == 1.0
          ? picture_
          : picture_.scaled(size, Qt::KeepAspectRatio,
                            zoom_ > 1 ? Qt::FastTransformation : Qt::SmoothTransformation)));
}

bool PictureView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != scroll_->viewport()) return false;
  if (event->type() == QEvent::Wheel) {
    auto* wheel = static_cast<QWheelEvent*>(event);
    if (!(wheel->modifiers() & Qt::ControlModifier)) return false;
    const int i = zoom_box_->currentIndex() + (wheel->angleDelta().y() > 0 ? 1 : -1);
    zoom_box_->setCurrentIndex(std::clamp(i, 0, zoom_box_->count() - 1));
    return true;
  }
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (event->type() == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton) {
    dragging_ = true;
    drag_from_ = mouse->pos();
    return true;
  }
  if (event->type() == QEvent::MouseMove && dragging_) {
    const QPoint d = mouse->pos() - drag_from_;
    drag_from_ = mouse->pos();
    scroll_->horizontalScrollBar()->setValue(scroll_->horizontalScrollBar()->value() - d.x());
    scroll_->verticalScrollBar()->setValue(scroll_->verticalScrollBar()->value() - d.y());
    return true;
  }
  if (event->type() == QEvent::MouseButtonRelease) dragging_ = false;
  return false;
}

}  // namespace ringcal::ui
