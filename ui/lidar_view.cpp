#include "lidar_view.h"

#include <Eigen/Geometry>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPointPicker.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <array>
#include <cmath>

#include "camera/projection.h"
#include "io/scan_io.h"
#include "pipeline/pose_regions.h"
#include "vtk_shapes.h"

namespace ringcal::ui {

namespace {

// Points drawn of one pose at most, every k-th of its scans' points: a 128-layer lidar's sweep is
// 262,144 points and a pose has several, more than VTK turns smoothly on a machine without a GPU.
constexpr size_t kMaxDrawnPoints = 200000;
// How near a click must fall to a point for "Pick target" to take it, as a share of the window's
// diagonal: about a point's spacing at the default view, so that a near miss still picks.
constexpr double kPickToleranceOfDiagonal = 0.01;

std::vector<std::filesystem::path> ScanFiles(const Dataset& dataset, size_t index) {
  std::vector<std::filesystem::path> files;
  for (const std::string& file : dataset.poses[index].scans) files.push_back(dataset.Resolve(file));
  return files;
}

// Every k-th point of the scans, at most kMaxDrawnPoints; a scan that cannot be read is left out
// (the pose table says why).
std::vector<ScanPoint> DrawnPoints(const std::vector<std::filesystem::path>& files) {
  std::vector<Scan> scans;
  size_t total = 0;
  for (const auto& file : files)
    if (auto scan = ReadScan(file)) {
      total += scan->points.size();
      scans.push_back(std::move(*scan));
    }
  const size_t step = total / kMaxDrawnPoints + 1;
  std::vector<ScanPoint> kept;
  kept.reserve(total / step + 1);
  size_t k = 0;
  for (const Scan& scan : scans)
    for (const ScanPoint& p : scan.points)
      if (k++ % step == 0) kept.push_back(p);
  return kept;
}

}  // namespace

QString LidarView::Legend(TargetType target) {
  if (target == TargetType::kChessboard)
    return tr(
        "edges: green = full weight · pale green: board points · white: rectangle fitted "
        "to the board · cyan: camera board and frustum · violet: region of interest");
  return tr(
      "border: green = full weight, red = down-weighted · white: lidar circle · cyan: "
      "camera circle and frustum · violet: region of interest");
}

void SetDefaultSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

LidarView::LidarView(QWidget* parent) : QWidget(parent) {
  widget_ = new QVTKOpenGLNativeWidget(this);
  window_ = vtkGenericOpenGLRenderWindow::New();
  renderer_ = vtkRenderer::New();
  renderer_->SetBackground(0.12, 0.13, 0.15);
  window_->AddRenderer(renderer_);
  widget_->setRenderWindow(window_);
  all_ = new QCheckBox(tr("All poses"));
  colour_ = new QComboBox;
  colour_->setObjectName("colourBy");
  colour_->addItems({tr("Colour by layer"), tr("Colour by intensity")});
  legend_ = new QLabel(Legend(TargetType::kRing));
  legend_->setWordWrap(true);
  pick_ = new QToolButton;
  pick_->setObjectName("pickTargetButton");
  pick_->setText(tr("Pick target"));
  pick_->setCheckable(true);
  pick_->setToolTip(
      tr("Then click the target's points: the lidar looks for the board only in a box around "
         "that point (for a scene with another holed board)"));
  auto* clear = new QToolButton;
  clear->setObjectName("clearBoxButton");
  clear->setText(tr("Clear box"));
  clear->setToolTip(tr("Forget the pose's own box (the dataset's lidar.roi, if any, applies)"));
  connect(clear, &QToolButton::clicked, this, &LidarView::clearBoxRequested);
  auto* reset = new QToolButton;
  reset->setObjectName("resetViewButton");
  reset->setText(tr("Reset view"));
  reset->setToolTip(tr("Back to the view from behind the lidar, on the target(s)"));
  connect(reset, &QToolButton::clicked, this, [this] {
    reset_camera_ = true;
    Rebuild();
  });
  widget_->installEventFilter(this);
  auto* bar = new QHBoxLayout;
  bar->addWidget(all_);
  bar->addWidget(colour_);
  bar->addWidget(pick_);
  bar->addWidget(clear);
  bar->addWidget(reset);
  bar->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  layout->addWidget(legend_);  // a row of its own: beside the controls it wrapped to five lines
  layout->addWidget(widget_, 1);
  connect(all_, &QCheckBox::toggled, this, [this] {
    reset_camera_ = true;
    Rebuild();
  });
  connect(colour_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { Rebuild(); });
}

LidarView::~LidarView() {
  Clear();
  renderer_->Delete();
  window_->Delete();
}

void LidarView::SetPoses(const Dataset& dataset, const std::vector<pipeline::PoseState>& poses,
                         const Intrinsics& intrinsics, int selected,
                         const std::optional<Rigid3>& T_camera_lidar) {
  if (selected != selected_ || dataset.root != dataset_.root) reset_camera_ = true;
  // The first pose's points come before its detection (MainWindow draws them as the dataset
  // opens): once the detection comes, the view frames the target, not the whole sweep.
  const auto detected = [](const std::vector<pipeline::PoseState>& p, int i) {
    return i >= 0 && static_cast<size_t>(i) < p.size() && p[static_cast<size_t>(i)].detected;
  };
  if (detected(poses, selected) && !detected(poses_, selected_)) reset_camera_ = true;
  if (dataset.root != dataset_.root) {
    points_.clear();
    loading_.clear();
    ++generation_;
  }
  dataset_ = dataset;
  legend_->setText(Legend(dataset.target.type));
  poses_ = poses;
  intrinsics_ = intrinsics;
  selected_ = selected;
  T_camera_lidar_ = T_camera_lidar;
  Rebuild();
}

void LidarView::SetAllPoses(bool all) {
  all_->setChecked(all);
}

void LidarView::Clear() {
  for (auto& [kind, actor] : actors_) {
    renderer_->RemoveViewProp(actor);
    actor->Delete();
  }
  actors_.clear();
  selected_points_ = nullptr;
}

int LidarView::ActorCount(const std::string& kind) const {
  return static_cast<int>(actors_.count(kind));
}

const std::vector<ScanPoint>& LidarView::PointsOf(size_t index) {
  auto it = points_.find(index);
  if (it != points_.end()) return it->second;
  return points_.emplace(index, DrawnPoints(ScanFiles(dataset_, index))).first->second;
}

const std::vector<ScanPoint>* LidarView::PointsOfOther(size_t index) {
  auto it = points_.find(index);
  if (it != points_.end()) return &it->second;
  if (loading_.insert(index).second) {
    auto* watcher = new QFutureWatcher<std::vector<ScanPoint>>(this);
    const int generation = generation_;
    connect(watcher, &QFutureWatcher<std::vector<ScanPoint>>::finished, this,
            [this, watcher, index, generation] {
              watcher->deleteLater();
              if (generation != generation_) return;  // another dataset since
              loading_.erase(index);
              points_.emplace(index, watcher->result());
              Rebuild();
            });
    watcher->setFuture(QtConcurrent::run(DrawnPoints, ScanFiles(dataset_, index)));
  }
  return nullptr;
}

QPoint LidarView::WidgetPointOf(const Eigen::Vector3d& lidar) const {
  renderer_->SetWorldPoint(lidar.x(), lidar.y(), lidar.z(), 1);
  renderer_->WorldToDisplay();
  const double* d = renderer_->GetDisplayPoint();
  // VTK's display origin is the bottom-left device pixel; Qt's the top-left logical one.
  const double ratio = widget_->devicePixelRatioF();
  return QPoint(static_cast<int>(std::lround(d[0] / ratio)),
                static_cast<int>(std::lround((window_->GetSize()[1] - 1 - d[1]) / ratio)));
}

std::optional<Eigen::Vector3d> LidarView::PickAt(const QPoint& point) const {
  vtkNew<vtkPointPicker> picker;
  picker->SetTolerance(kPickToleranceOfDiagonal);
  picker->PickFromListOn();
  if (!selected_points_) return std::nullopt;
  picker->AddPickList(selected_points_);  // the selected pose's points, with All poses on too
  const double ratio = widget_->devicePixelRatioF();
  const double x = point.x() * ratio, y = window_->GetSize()[1] - 1 - point.y() * ratio;
  const bool hit = picker->Pick(x, y, 0, renderer_) && picker->GetPointId() >= 0;
  // The point picked, or where the click's ray leaves the view (a click in a hole with nothing
  // behind it).
  Eigen::Vector3d behind;
  if (hit) {
    const double* p = picker->GetPickPosition();
    behind = Eigen::Vector3d(p[0], p[1], p[2]);
  } else {
    renderer_->SetDisplayPoint(x, y, 1.0);  // the far clipping plane
    renderer_->DisplayToWorld();
    const double* w = renderer_->GetWorldPoint();
    if (!(std::abs(w[3]) > 0)) return std::nullopt;
    behind = Eigen::Vector3d(w[0], w[1], w[2]) / w[3];
  }
  const auto drawn = points_.find(static_cast<size_t>(selected_));
  if (selected_ < 0 || drawn == points_.end()) return hit ? std::optional(behind) : std::nullopt;
  std::vector<Eigen::Vector3d> points;
  points.reserve(drawn->second.size());
  for (const ScanPoint& q : drawn->second) points.emplace_back(q.x, q.y, q.z);
  double eye[3];
  renderer_->GetActiveCamera()->GetPosition(eye);
  const Eigen::Vector3d target = pipeline::TargetAlongRay(
      points, Eigen::Vector3d(eye[0], eye[1], eye[2]), behind, dataset_.target);
  if (!hit && target == behind) return std::nullopt;
  return target;
}

bool LidarView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != widget_ || !pick_->isChecked() || event->type() != QEvent::MouseButtonPress)
    return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (mouse->button() != Qt::LeftButton) return false;
  // A click beside every point leaves Pick target on for another try.
  const auto point = PickAt(mouse->pos());
  if (!point) return true;
  pick_->setChecked(false);
  emit targetPicked(*point);
  return true;  // the click picks; it does not turn the view
}

void LidarView::Rebuild() {
  Clear();
  if (!dataset_.poses.empty()) AddAxes();
  for (size_t i = 0; i < poses_.size() && i < dataset_.poses.size(); ++i) {
    const bool selected = static_cast<int>(i) == selected_;
    if (selected || all_->isChecked()) AddPose(i, selected);
    // With every pose drawn, which is which.
    if (all_->isChecked() && poses_[i].detected && poses_[i].lidar.HasFit())
      AddLabel(dataset_.poses[i].id, poses_[i].lidar.centre + Eigen::Vector3d(0, 0, 0.45));
  }
  if (T_camera_lidar_ && intrinsics_.fx > 0 && intrinsics_.image_width > 0) {
    // The camera's frustum to 1 m ahead, in the lidar frame (a fisheye's corners past 90 deg
    // off the axis left out).
    const Rigid3 T_lidar_camera = T_camera_lidar_->Inverse();
    const Eigen::Vector3d o = T_lidar_camera * Eigen::Vector3d::Zero();
    const double w = intrinsics_.image_width - 1, h = intrinsics_.image_height - 1;
    std::vector<Eigen::Vector3d> corners;
    for (const Eigen::Vector3d& r : PixelRays(intrinsics_, {{0, 0}, {w, 0}, {w, h}, {0, h}}))
      if (r.z() > 0) corners.push_back(T_lidar_camera * Eigen::Vector3d(r / r.z()));
    const Rgb colour{0, 220, 255};
    Add("frustum", Polyline(corners, colour, 1.5f, true));
    for (const Eigen::Vector3d& c : corners) Add("frustum", Polyline({o, c}, colour, 1.5f, false));
  }
  if (reset_camera_ && !actors_.empty()) {
    // From behind, left of and above the lidar, looking at the target(s): the wall and the
    // ground behind them would make them specks if the whole scene were framed.
    Eigen::Vector3d focus = Eigen::Vector3d::Zero();
    int n = 0;
    for (size_t i = 0; i < poses_.size(); ++i) {
      const bool shown = static_cast<int>(i) == selected_ || all_->isChecked();
      if (shown && poses_[i].detected && poses_[i].lidar.HasFit()) {
        focus += poses_[i].lidar.centre;
        ++n;
      }
    }
    if (n > 0) {
      focus /= n;
      const double range = focus.norm();
      const Eigen::Vector3d eye = focus * 0.25 + Eigen::Vector3d(-0.45, 0.35, 0.3) * range;
      vtkCamera* camera = renderer_->GetActiveCamera();
      camera->SetFocalPoint(focus.data());
      camera->SetPosition(eye.data());
      camera->SetViewUp(0, 0, 1);
      camera->SetViewAngle(40);
      // Moved along that direction until the targets, the lidar's axes and (calibrated) the
      // camera's frustum are all in view.
      Eigen::AlignedBox3d box(Eigen::Vector3d::Zero());
      for (size_t i = 0; i < poses_.size(); ++i) {
        const bool shown = static_cast<int>(i) == selected_ || all_->isChecked();
        if (shown && poses_[i].detected && poses_[i].lidar.HasFit())
          box.extend(poses_[i].lidar.centre + Eigen::Vector3d::Constant(0.5)),
              box.extend(poses_[i].lidar.centre - Eigen::Vector3d::Constant(0.5));
      }
      box.extend(Eigen::Vector3d::Constant(1.0));  // the axes
      if (T_camera_lidar_) box.extend(T_camera_lidar_->Inverse() * Eigen::Vector3d(0, 0, 1));
      double bounds[6] = {box.min().x(), box.max().x(), box.min().y(),
                          box.max().y(), box.min().z(), box.max().z()};
      renderer_->ResetCamera(bounds);
      renderer_->ResetCameraClippingRange();
    } else {
      renderer_->ResetCamera();
    }
    reset_camera_ = false;
  }
  window_->Render();
  widget_->update();
}

}  // namespace ringcal::ui
