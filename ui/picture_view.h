// A picture tab of the workbench: the picture in a scroll area (pan with the scroll bars or by
// dragging), zoom (the combo box, or Ctrl + wheel), and a row of controls of the tab's own
// (layer toggles, opacity) that ask for the picture to be drawn again. The row is a tool bar: on
// a narrow window the controls that do not fit move into its extension menu, so the row does not
// hold the tab (and the docks beside it) wider than the picture needs. In region mode a drag
// draws a rectangle instead of panning, and the rectangle comes out in picture pixels.
#pragma once

#include <QImage>
#include <QWidget>

class QComboBox;
class QRubberBand;
class QToolBar;
class QLabel;
class QScrollArea;

namespace ringcal::ui {

class PictureView : public QWidget {
  Q_OBJECT

 public:
  PictureView(const QString& name, const QString& placeholder, QWidget* parent = nullptr);
  void SetPicture(const QImage& picture);  // null: the placeholder text
  void SetPlaceholder(const QString& text);
  // A line over the picture's top-left corner that stays there as it scrolls ("" hides it).
  void SetCaption(const QString& text);
  QString caption() const;
  void SetZoom(double zoom);  // 1 = one image pixel per screen pixel
  void SetFit();              // the whole picture in the view, kept as the view resizes (default)
  // The zoom Ctrl + wheel gives: the picture's point under `viewport_point` stays under it.
  void ZoomAt(double zoom, const QPoint& viewport_point);
  double zoom() const { return zoom_; }
  QLabel* label() const { return label_; }
  // Adds a control to the row, after the zoom and the controls added before.
  void AddControl(QWidget* control);
  // Region mode: the next drag draws a rectangle (regionDrawn), then the view pans again.
  void SetRegionMode(bool on);
  bool region_mode() const { return region_mode_; }
  // A point of the scroll area's viewport in picture pixels (continuous: the top-left pixel's
  // centre is (0.5, 0.5)); outside the picture too.
  QPointF ToPicture(const QPoint& viewport_point) const;
  QWidget* viewport() const;

 signals:
  void redrawRequested();  // a control of the row changed
  // A rectangle dragged in region mode, in whole picture pixels, clipped to the picture; an
  // empty one (a click, or a drag off the picture) is not sent.
  void regionDrawn(const QRect& picture_rect);
  void regionModeChanged(bool on);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void keyPressEvent(class QKeyEvent* event) override;

 private:
  void Show();
  bool RegionEvent(QEvent* event, class QMouseEvent* mouse);

  QLabel* label_ = nullptr;
  QLabel* caption_ = nullptr;
  QScrollArea* scroll_ = nullptr;
  QComboBox* zoom_box_ = nullptr;
  QToolBar* controls_ = nullptr;
  QImage picture_;
  double zoom_ = 1.0;  // the scale shown, the fitted one too
  bool fit_ = true;
  QPoint drag_from_;
  bool dragging_ = false;
  bool region_mode_ = false;
  QRubberBand* band_ = nullptr;
};

}  // namespace ringcal::ui
