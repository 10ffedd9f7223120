// The 3D lidar view (VTK): the selected pose's scan points coloured by layer or intensity, the
// hole's border points coloured by their robust weight, the fitted circle with its normal and the
// board plane; optionally every pose at once; after a calibration, the camera frustum and the
// camera's circles carried into the lidar frame beside the lidar's; the selected pose's region of
// interest as a violet box; the lidar frame's axes, and with every pose drawn each one's id. Reset
// view frames the targets, the axes and the frustum. Drawing only, but for Pick target: a click
// on the scan points gives the point clicked, for a box around the target.
#pragma once

#include <QWidget>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "domain/scan.h"
#include "geometry/rigid3.h"
#include "pipeline/session.h"

class QCheckBox;
class QLabel;
class QToolButton;
class QComboBox;
class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkProp;
class vtkRenderer;
class vtkGenericOpenGLRenderWindow;

namespace ringcal::ui {

// VTK's OpenGL needs this default surface format set before the QApplication is made.
void SetDefaultSurfaceFormat();

class LidarView : public QWidget {
  Q_OBJECT

 public:
  explicit LidarView(QWidget* parent = nullptr);
  ~LidarView() override;

  // What to draw: the dataset's poses with their detections, the selected one (-1: none), and
  // the transform once calibrated.
  void SetPoses(const Dataset& dataset, const std::vector<pipeline::PoseState>& poses,
                const Intrinsics& intrinsics, int selected,
                const std::optional<Rigid3>& T_camera_lidar);
  void SetAllPoses(bool all);
  void Clear();

  // Actors on the stage by kind: "points", "border", "circle", "normal", "plane",
  // "camera-circle", "frustum", "axes", "label"; for a chessboard "board-points", "rectangle",
  // "camera-board".
  int ActorCount(const std::string& kind) const;
  QVTKOpenGLNativeWidget* vtk_widget() const { return widget_; }
  // What a click at `point` of the VTK widget (Qt's coordinates) points at: the scan point drawn
  // there, or the ring target in front of it when the click falls in its hole
  // (pipeline::TargetAlongRay); nothing when no point is drawn near the click.
  std::optional<Eigen::Vector3d> PickAt(const QPoint& point) const;
  // Where `lidar` (lidar frame) is drawn in the VTK widget, in Qt's coordinates.
  QPoint WidgetPointOf(const Eigen::Vector3d& lidar) const;
  QToolButton* pick_button() const { return pick_; }

 signals:
  // Pick target then a click on the scan points: the point clicked, in the lidar frame.
  void targetPicked(const Eigen::Vector3d& point);
  void clearBoxRequested();  // the Clear box button

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void Rebuild();
  // The points of a pose's scans that are drawn, read once per dataset (the view is rebuilt on
  // every selection, toggle and solve; "All poses" would otherwise read every scan each time).
  // Every k-th point, at most kMaxDrawnPoints (lidar_view.cpp): the detector sees them all.
  const std::vector<ScanPoint>& PointsOf(size_t index);
  // The same for a pose other than the selected one: nullptr until a worker thread has read its
  // scans (the view is rebuilt then), so that "All poses" never blocks the window.
  const std::vector<ScanPoint>* PointsOfOther(size_t index);
  void AddPose(size_t index, bool selected);
  // A chessboard pose's board: its points, fitted rectangle and plane, the camera's outline.
  void AddBoard(const pipeline::PoseState& pose, bool selected);
  // What the colours mean, for the target's type.
  static QString Legend(TargetType target);
  void AddBox(const LidarBox& box);  // the pose's region of interest, as kind "roi"
  void Add(const std::string& kind, vtkProp* actor);
  // A pose's id beside its circle (kind "label"), with All poses on.
  void AddLabel(const std::string& text, const Eigen::Vector3d& at);
  // The lidar frame's axes at its origin, 1 m long: x red, y green, z blue (kind "axes").
  void AddAxes();

  QVTKOpenGLNativeWidget* widget_ = nullptr;
  QCheckBox* all_ = nullptr;
  QLabel* legend_ = nullptr;
  QComboBox* colour_ = nullptr;
  QToolButton* pick_ = nullptr;
  vtkActor* selected_points_ = nullptr;  // the selected pose's point cloud, among actors_
  vtkGenericOpenGLRenderWindow* window_ = nullptr;
  vtkRenderer* renderer_ = nullptr;
  std::multimap<std::string, vtkProp*> actors_;  // actors, and the poses' text labels
  std::map<size_t, std::vector<ScanPoint>> points_;
  std::set<size_t> loading_;  // poses whose points a worker is reading
  int generation_ = 0;        // which dataset a worker's points belong to

  Dataset dataset_;
  std::vector<pipeline::PoseState> poses_;
  Intrinsics intrinsics_;
  int selected_ = -1;
  std::optional<Rigid3> T_camera_lidar_;
  bool reset_camera_ = true;
};

}  // namespace ringcal::ui
