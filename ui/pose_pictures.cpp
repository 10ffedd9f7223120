#include "pose_pictures.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "camera/projection.h"
#include "io/image_io.h"

namespace ringcal::ui {

namespace {

QImage ToQImage(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888)
      .copy();
}

QPolygonF ToPolygon(const std::vector<Eigen::Vector2d>& pts) {
  QPolygonF poly;
  for (const auto& p : pts) poly << QPointF(p.x(), p.y());
  return poly;
}

}  // namespace

QImage DetectionPicture(const Dataset& dataset, const PoseEntry& entry,
                        const pipeline::PoseState& pose, const Intrinsics& k,
                        const std::optional<Rigid3>& T, const DetectionLayers& layers) {
  auto image = ReadImage(dataset.Resolve(entry.image), ImageColor::kColor);
  if (!image) return {};
  QImage picture = ToQImage(*image);
  QPainter painter(&picture);
  if (entry.image_roi) {
    // The part the camera looks in stays bright; the rest dims, inside a dashed frame.
    const ImageRoi& r = *entry.image_roi;
    const QRect roi(r.x, r.y, r.width, r.height);
    QPainterPath outside;
    outside.addRect(picture.rect());
    QPainterPath inside;
    inside.addRect(roi);
    painter.fillPath(outside.subtracted(inside), QColor(0, 0, 0, 120));
    painter.setPen(QPen(QColor(170, 110, 255), 2.0, Qt::DashLine));
    painter.drawRect(QRectF(roi).adjusted(-0.5, -0.5, 0.5, 0.5));
  }
  painter.setRenderHint(QPainter::Antialiasing);
  const CameraDetection& c = pose.camera;
  const ChessboardCameraDetection& board = pose.board_camera;
  if (pose.detected && !board.corners.empty()) {
    // A chessboard: its corners (the ring's edge points' yellow), the board's outline and centre
    // from its pose (green).
    painter.setPen(QPen(QColor(255, 200, 0), 1.5));
    if (layers.edges)
      for (const Eigen::Vector2d& p : board.corners)
        painter.drawEllipse(QPointF(p.x(), p.y()), 3.0, 3.0);
    if (board.usable) {
      painter.setPen(QPen(QColor(60, 220, 60), 1.2));
      if (layers.ellipses)
        painter.drawPolygon(ToPolygon(pipeline::OutlineInImage(board.outline, k)));
      const auto centre = ProjectPoints(k, {board.centre});
      if (layers.centre && board.centre.z() > 0) {
        const QPointF m(centre[0].x(), centre[0].y());
        painter.setPen(QPen(QColor(60, 220, 60), 1.5));
        painter.drawLine(m + QPointF(-5, 0), m + QPointF(5, 0));
        painter.drawLine(m + QPointF(0, -5), m + QPointF(0, 5));
      }
    }
  } else if (pose.detected && (c.usable || c.outer.a > 0)) {
    painter.setPen(QPen(QColor(60, 220, 60), 1.2));
    if (layers.ellipses)
      for (const Ellipse* e : {&c.outer, &c.inner})
        painter.drawPolygon(ToPolygon(pipeline::EllipseInImage(*e, k, c.view)));
    painter.setPen(QPen(QColor(255, 200, 0), 1.0));
    if (layers.edges)
      for (const auto* edges : {&c.outer_edges, &c.inner_edges})
        for (const Eigen::Vector2d& p : *edges) painter.drawPoint(QPointF(p.x(), p.y()));
    const auto centre = pipeline::EllipseInImage(c.inner, k, c.view, 4);
    if (layers.centre && !centre.empty()) {
      const QPointF m(0.5 * (centre[0].x() + centre[2].x()), 0.5 * (centre[0].y() + centre[2].y()));
      painter.setPen(QPen(QColor(60, 220, 60), 1.5));
      painter.drawLine(m + QPointF(-5, 0), m + QPointF(5, 0));
      painter.drawLine(m + QPointF(0, -5), m + QPointF(0, 5));
    }
  }
  if (pose.detected && !c.rings_in_view.empty()) {
    // Several rings in view: each one outlined and numbered, in orange.
    painter.setPen(QPen(QColor(255, 150, 40), 1.5));
    for (size_t i = 0; i < c.rings_in_view.size(); ++i) {
      const Ellipse& e = c.rings_in_view[i];
      QPolygonF outline;
      for (int j = 0; j < 96; ++j) {
        const Eigen::Vector2d p = e.PointAt(2 * M_PI * j / 96);
        outline << QPointF(p.x(), p.y());
      }
      painter.drawPolygon(outline);
      painter.drawText(QPointF(e.centre.x() - 4, e.centre.y() - e.a - 6),
                       QString::number(static_cast<int>(i) + 1));
    }
  }
  if (T && pose.lidar.usable && layers.lidar_circle) {
    painter.setPen(QPen(QColor(255, 60, 255), 1.5));
    if (pose.board_choice >= 0) {  // a chessboard: the rectangle fitted in the scan
      painter.drawPolygon(ToPolygon(pipeline::LidarRectangleInImage(pose, *T, k)));
    } else {
      painter.drawPolygon(
          ToPolygon(pipeline::LidarCircleInImage(pose.lidar, *T, k, dataset.target.inner_radius)));
    }
  }
  return picture;
}

QImage OverlayPicture(const Dataset& dataset, const PoseEntry& entry,
                      const pipeline::PoseState& pose, const Intrinsics& k, const Rigid3& T,
                      const pipeline::OverlayOptions& options) {
  auto picture = pipeline::PoseOverlay(dataset, entry, &pose, T, k, options);
  return picture ? ToQImage(*picture) : QImage();
}

}  // namespace ringcal::ui
