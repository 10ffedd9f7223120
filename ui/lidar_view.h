// The 3D lidar view (VTK): the selected pose's scan points coloured by layer or intensity, the
// hole's border points coloured by their robust weight, the fitted circle with its normal and the
// board plane; optionally every pose at once; after a calibration, the camera frustum and the
// camera's circles carried into the lidar frame beside the lidar's; the selected pose's region of
// interest as a violet box. Drawing only.
#pragma once

#include <QWidget>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry/rigid3.h"
#include "io/scan_io.h"
#include "pipeline/session.h"

class QCheckBox;
class QComboBox;
class QVTKOpenGLNativeWidget;
class vtkActor;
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
  // "camera-circle", "frustum".
  int ActorCount(const std::string& kind) const;
  QVTKOpenGLNativeWidget* vtk_widget() const { return widget_; }

 private:
  void Rebuild();
  // A pose's scans, read once per dataset (the view is rebuilt on every selection, toggle and
  // solve; "All poses" would otherwise read every scan each time).
  const std::vector<Scan>& ScansOf(size_t index);
  void AddPose(size_t index, bool selected);
  void AddBox(const LidarBox& box);  // the pose's region of interest, as kind "roi"
  void Add(const std::string& kind, vtkActor* actor);

  QVTKOpenGLNativeWidget* widget_ = nullptr;
  QCheckBox* all_ = nullptr;
  QComboBox* colour_ = nullptr;
  vtkGenericOpenGLRenderWindow* window_ = nullptr;
  vtkRenderer* renderer_ = nullptr;
  std::multimap<std::string, vtkActor*> actors_;
  std::map<size_t, std::vector<Scan>> scans_;

  Dataset dataset_;
  std::vector<pipeline::PoseState> poses_;
  Intrinsics intrinsics_;
  int selected_ = -1;
  std::optional<Rigid3> T_camera_lidar_;
  bool reset_camera_ = true;
};

}  // namespace ringcal::ui
