#include "picture_view.h"

#include <QComboBox>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPixmap>
#include <QRubberBand>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace ringcal::ui {

namespace {
// Screen pixels per image pixel: beyond 16 a pixel is a tile and nothing more is seen; below 0.1
// chosen (0.05 fitted, so that a large image fits a small window) the ring is a few pixels.
constexpr double kMaxZoom = 16, kMinZoom = 0.1, kMinFitZoom = 0.05;
// A zoom step equal to the present zoom up to rounding is not the next one (ratio).
constexpr double kZoomStepTolerance = 1.001;
// px of the image: a drag narrower or lower than this is a click or a twitch of the mouse, not a
// region (a region of 1 px, which the manifest takes, can still be typed into it).
constexpr int kMinDrawnRegionSidePx = 2;
}  // namespace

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
  caption_ = new QLabel(scroll_->viewport());
  caption_->setObjectName(name + "Caption");
  caption_->setStyleSheet(
      "QLabel { background: rgba(0, 0, 0, 150); color: white; padding: 2px 6px; }");
  caption_->setAttribute(Qt::WA_TransparentForMouseEvents);  // drags and clicks go on through
  caption_->hide();
  zoom_box_ = new QComboBox;
  zoom_box_->addItem(tr("Fit"), 0.0);  // the whole picture in the view, as the view resizes
  for (int percent : {25, 50, 100, 150, 200, 300, 400, 800})
    zoom_box_->addItem(QString("%1 %").arg(percent), percent / 100.0);
  zoom_box_->setCurrentIndex(0);
  controls_ = new QToolBar;
  controls_->setMovable(false);
  // The zoom first: on a narrow view the tool bar moves its last controls into the menu.
  controls_->addWidget(new QLabel(tr("Zoom") + " "));
  controls_->addWidget(zoom_box_);
  controls_->addSeparator();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 2, 0, 0);
  layout->addWidget(controls_);
  layout->addWidget(scroll_, 1);
  connect(zoom_box_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    const double zoom = zoom_box_->currentData().toDouble();
    if (zoom > 0)
      SetZoom(zoom);
    else
      SetFit();
  });
}

void PictureView::AddControl(QWidget* control) {
  controls_->addWidget(control);
}

void PictureView::keyPressEvent(QKeyEvent* event) {
  // Escape leaves region mode without a rectangle (from the tab's controls too: they pass it on).
  if (event->key() == Qt::Key_Escape && region_mode_) {
    SetRegionMode(false);
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

void PictureView::SetRegionMode(bool on) {
  if (on == region_mode_) return;
  region_mode_ = on;
  scroll_->viewport()->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  if (!on && band_) band_->hide();
  emit regionModeChanged(on);
}

QWidget* PictureView::viewport() const {
  return scroll_->viewport();
}

QPointF PictureView::ToPicture(const QPoint& viewport_point) const {
  // The label fills the viewport (or more, when zoomed in) and centres the pixmap.
  const QPoint in_label = label_->mapFrom(scroll_->viewport(), viewport_point);
  const QSizeF shown = QSizeF(picture_.size()) * zoom_;
  const QPointF corner((label_->width() - shown.width()) / 2,
                       (label_->height() - shown.height()) / 2);
  return (QPointF(in_label) - corner) / zoom_;
}

void PictureView::SetCaption(const QString& text) {
  caption_->setText(text);
  caption_->adjustSize();
  caption_->move(6, 6);
  caption_->setVisible(!text.isEmpty());
  caption_->raise();
}

QString PictureView::caption() const {
  return caption_->isVisible() ? caption_->text() : QString();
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
  fit_ = false;
  zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
  const int i = zoom_box_->findData(zoom_);
  if (i >= 0 && i != zoom_box_->currentIndex()) zoom_box_->setCurrentIndex(i);
  Show();
}

void PictureView::ZoomAt(double zoom, const QPoint& viewport_point) {
  const QPointF under = ToPicture(viewport_point);  // the picture's point under the cursor
  SetZoom(zoom);
  if (picture_.isNull()) return;
  // The label at its new size now, not at the next layout pass, so the scroll bars have their
  // new ranges; then scrolled so that `under` is at `viewport_point` again.
  label_->resize(label_->sizeHint().expandedTo(scroll_->viewport()->size()));
  const QSizeF shown = QSizeF(picture_.size()) * zoom_;
  const QPointF corner((label_->width() - shown.width()) / 2,
                       (label_->height() - shown.height()) / 2);
  const QPointF at = corner + under * zoom_ - QPointF(viewport_point);
  scroll_->horizontalScrollBar()->setValue(static_cast<int>(std::lround(at.x())));
  scroll_->verticalScrollBar()->setValue(static_cast<int>(std::lround(at.y())));
}

void PictureView::SetFit() {
  fit_ = true;
  if (zoom_box_->currentIndex() != 0) zoom_box_->setCurrentIndex(0);
  Show();
}

void PictureView::Show() {
  if (picture_.isNull()) {
    label_->setPixmap({});
    return;
  }
  if (fit_) {
    // The viewport as it is with no scroll bars: a fitted picture needs none.
    const QSize room = scroll_->size() - QSize(2, 2) * scroll_->frameWidth();
    zoom_ = std::clamp(std::min(static_cast<double>(room.width()) / picture_.width(),
                                static_cast<double>(room.height()) / picture_.height()),
                       kMinFitZoom, kMaxZoom);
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
  if (event->type() == QEvent::Resize && fit_) {
    Show();
    return false;
  }
  if (event->type() == QEvent::Wheel) {
    auto* wheel = static_cast<QWheelEvent*>(event);
    if (!(wheel->modifiers() & Qt::ControlModifier)) return false;
    // To the next percentage of the box above or below the scale shown (a fitted one too).
    const bool in = wheel->angleDelta().y() > 0;
    int next = -1;
    for (int i = 1; i < zoom_box_->count(); ++i) {  // item 0 is Fit
      const double z = zoom_box_->itemData(i).toDouble();
      if (in && z > zoom_ * kZoomStepTolerance) {
        next = i;
        break;
      }
      if (!in && z < zoom_ / kZoomStepTolerance) next = i;
    }
    if (next > 0) ZoomAt(zoom_box_->itemData(next).toDouble(), wheel->position().toPoint());
    return true;
  }
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (region_mode_ && !picture_.isNull()) return RegionEvent(event, mouse);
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

bool PictureView::RegionEvent(QEvent* event, QMouseEvent* mouse) {
  if (event->type() == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton) {
    dragging_ = true;
    drag_from_ = mouse->pos();
    if (!band_) band_ = new QRubberBand(QRubberBand::Rectangle, scroll_->viewport());
    band_->setGeometry(QRect(drag_from_, QSize()));
    band_->show();
    return true;
  }
  if (event->type() == QEvent::MouseMove && dragging_) {
    band_->setGeometry(QRect(drag_from_, mouse->pos()).normalized());
    return true;
  }
  if (event->type() == QEvent::MouseButtonRelease && dragging_) {
    dragging_ = false;
    band_->hide();
    const QPointF a = ToPicture(drag_from_), b = ToPicture(mouse->pos());
    // Whole pixels the rectangle touches, within the picture.
    const QRect drawn(QPoint(static_cast<int>(std::floor(std::min(a.x(), b.x()))),
                             static_cast<int>(std::floor(std::min(a.y(), b.y())))),
                      QPoint(static_cast<int>(std::ceil(std::max(a.x(), b.x()))) - 1,
                             static_cast<int>(std::ceil(std::max(a.y(), b.y()))) - 1));
    const QRect rect = drawn & picture_.rect();
    SetRegionMode(false);
    if (rect.width() >= kMinDrawnRegionSidePx && rect.height() >= kMinDrawnRegionSidePx)
      emit regionDrawn(rect);
    return true;
  }
  return event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseMove;
}

}  // namespace ringcal::ui
