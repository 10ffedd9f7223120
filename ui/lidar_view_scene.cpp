// What the 3D lidar view draws: a pose's points (coloured by range, the board's and the hole's
// border picked out), its fitted circle or board, the regions' boxes, the axes and the labels.
#include <Eigen/Geometry>

#include <vtkBillboardTextActor3D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <QCheckBox>
#include <QComboBox>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <algorithm>
#include <array>
#include <cmath>

#include "camera/projection.h"
#include "lidar_view.h"
#include "vtk_shapes.h"

namespace ringcal::ui {

namespace {

// Points drawn of each pose other than the selected one, in "All poses" (the selected one's are
// at most lidar_view.cpp's kMaxDrawnPoints).
constexpr size_t kMaxDrawnPerOtherPose = 40000;

}  // namespace

void LidarView::Add(const std::string& kind, vtkProp* actor) {
  actor->Register(nullptr);
  renderer_->AddViewProp(actor);
  actors_.emplace(kind, actor);
}

void LidarView::AddLabel(const std::string& text, const Eigen::Vector3d& at) {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(text.c_str());
  label->SetPosition(at.x(), at.y(), at.z());
  label->GetTextProperty()->SetFontSize(15);
  label->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  label->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  label->GetTextProperty()->SetBackgroundOpacity(0.5);
  Add("label", label);
}

void LidarView::AddAxes() {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  Add("axes", Polyline({o, Eigen::Vector3d::UnitX()}, {230, 60, 60}, 2.5f, false));
  Add("axes", Polyline({o, Eigen::Vector3d::UnitY()}, {60, 200, 60}, 2.5f, false));
  Add("axes", Polyline({o, Eigen::Vector3d::UnitZ()}, {80, 120, 255}, 2.5f, false));
  AddLabel("lidar", Eigen::Vector3d(0, 0, -0.15));
}

void LidarView::AddPose(size_t index, bool selected) {
  const pipeline::PoseState& pose = poses_[index];
  const double radius = dataset_.target.inner_radius;
  if (selected || all_->isChecked()) {
    std::vector<Eigen::Vector3d> pts;
    std::vector<Rgb> colours;
    static const std::vector<ScanPoint> kNone;
    const std::vector<ScanPoint>* read = selected ? &PointsOf(index) : PointsOfOther(index);
    const std::vector<ScanPoint>& points = read ? *read : kNone;
    // Scans without layers (a non-repetitive lidar) have none to colour by, which would paint
    // them one colour: their intensity, which shows the black ring, is what they are drawn in,
    // and the combo says so.
    const bool layered =
        std::any_of(points.begin(), points.end(), [](const ScanPoint& p) { return p.layer >= 0; });
    if (selected && !points.empty()) {
      if (auto* model = qobject_cast<QStandardItemModel*>(colour_->model()))
        model->item(0)->setEnabled(layered);
      if (!layered && colour_->currentIndex() == 0) {
        const QSignalBlocker quiet(colour_);
        colour_->setCurrentIndex(1);
      }
    }
    const bool by_intensity = colour_->currentIndex() == 1 || !layered;
    // Beside the selected pose, each other pose of "All poses" more thinly still.
    const size_t step = selected ? 1 : points.size() / kMaxDrawnPerOtherPose + 1;
    float top = 1;
    for (const ScanPoint& p : points) top = std::max(top, p.intensity);
    for (size_t i = 0; i < points.size(); i += step) {
      const ScanPoint& p = points[i];
      pts.emplace_back(p.x, p.y, p.z);
      if (by_intensity) {
        const auto v = static_cast<unsigned char>(60 + 195 * p.intensity / top);
        colours.push_back({v, v, static_cast<unsigned char>(v / 2)});
      } else {
        colours.push_back(LayerColour(p.layer));
      }
    }
    if (!pts.empty()) {
      const vtkSmartPointer<vtkActor> cloud = PointCloud(pts, colours, selected ? 2.0f : 1.0f);
      Add("points", cloud);
      if (selected) selected_points_ = cloud;
    }
  }
  const auto& box = dataset_.LidarRoiOf(dataset_.poses[index]);
  if (box && selected) AddBox(*box);
  if (!pose.detected || !pose.load_error.empty()) return;
  const lidar::LidarDetection& d = pose.lidar;
  if (!d.border.empty()) {
    std::vector<Eigen::Vector3d> pts;
    std::vector<Rgb> colours;
    for (const lidar::BorderPoint& b : d.border) {
      pts.push_back(b.point);
      colours.push_back(WeightColour(b.weight));
    }
    Add("border", PointCloud(pts, colours, selected ? 7.0f : 4.0f));
  }
  if (!d.HasFit()) return;
  const Rgb white{240, 240, 240};
  if (pose.board_choice >= 0) {
    AddBoard(pose, selected);
    return;
  }
  Add("circle",
      Polyline(CirclePoints(d.centre, d.normal, radius), white, selected ? 3.0f : 2.0f, true));
  Add("normal", Polyline({d.centre, d.centre + 0.3 * d.normal}, {255, 200, 0}, 2.0f, false));
  const double half = dataset_.target.board_width.value_or(2.4 * dataset_.target.outer_radius) / 2;
  const Eigen::Vector3d e1 = d.normal.unitOrthogonal() * half, e2 = d.normal.cross(e1);
  Add("plane", Pane(d.centre - e1 - e2, d.centre + e1 - e2, d.centre - e1 + e2));
  if (T_camera_lidar_ && pose.camera.usable) {
    const Rigid3 T_lidar_camera = T_camera_lidar_->Inverse();
    const Eigen::Vector3d c = T_lidar_camera * pose.camera.centre;
    const Eigen::Vector3d n = T_lidar_camera.RotationMatrix() * pose.camera.normal;
    Add("camera-circle", Polyline(CirclePoints(c, n, radius), {0, 220, 255}, 2.0f, true));
  }
}

void LidarView::AddBoard(const pipeline::PoseState& pose, bool selected) {
  // A chessboard's board: its points (pale green), its rectangle fitted in the scan (white) on a
  // pane of its plane, and after a calibration the camera's board outline taken into the lidar
  // frame (cyan).
  const lidar::LidarDetection& d = pose.lidar;
  const lidar::RectangleFit& r =
      pose.board_candidates[static_cast<size_t>(pose.board_choice)].rectangle;
  if (selected && !d.board_points.empty())
    Add("board-points",
        PointCloud(d.board_points, std::vector<Rgb>(d.board_points.size(), Rgb{150, 255, 150}),
                   3.0f));
  Add("normal", Polyline({d.centre, d.centre + 0.3 * d.normal}, {255, 200, 0}, 2.0f, false));
  if (r.usable) {
    Add("rectangle", Polyline({r.corners.begin(), r.corners.end()}, {240, 240, 240},
                              selected ? 3.0f : 2.0f, true));
    Add("plane", Pane(r.corners[0], r.corners[1], r.corners[3]));
  }
  if (T_camera_lidar_ && pose.board_camera.usable) {
    const Rigid3 T_lidar_camera = T_camera_lidar_->Inverse();
    std::vector<Eigen::Vector3d> outline;
    for (const Eigen::Vector3d& c : pose.board_camera.outline)
      outline.push_back(T_lidar_camera * c);
    Add("camera-board", Polyline(outline, {0, 220, 255}, 2.0f, true));
  }
}

void LidarView::AddBox(const LidarBox& box) {
  // Its bottom and top faces, and the four edges between them (violet, as the frame in the image
  // view).
  const Rgb violet{170, 110, 255};
  auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? box.max[0] : box.min[0], (i & 2) ? box.max[1] : box.min[1],
                           (i & 4) ? box.max[2] : box.min[2]);
  };
  for (int z : {0, 4})
    Add("roi",
        Polyline({corner(z), corner(z + 1), corner(z + 3), corner(z + 2)}, violet, 1.5f, true));
  for (int i = 0; i < 4; ++i) Add("roi", Polyline({corner(i), corner(i + 4)}, violet, 1.5f, false));
}

}  // namespace ringcal::ui
