// The workbench's main window: the pose list, the selected pose's image with its detections and
// its overlay, the results panel and the log. It drives a pipeline::Session through a JobRunner
// and computes no geometry itself.
#pragma once

#include <QImage>
#include <QMainWindow>
#include <QString>
#include <functional>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "pipeline/session.h"
#include "pose_pictures.h"
#include "session_edits.h"

class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTableView;
class QSortFilterProxyModel;
class QSplitter;
class QStackedWidget;
class QTabWidget;
class QUndoStack;
class QAction;
class QDragEnterEvent;
class QDropEvent;

namespace ringcal::ui {

class JobRunner;
class PoseTableModel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a dataset folder or manifest and starts detecting its poses on the worker. On failure
  // shows a dialog naming the file and the reason, keeps whatever was open before, returns false.
  bool OpenDataset(const QString& path);
  // Opens the sample dataset bundled with ringcal (resources/sample); false when it is missing.
  bool OpenSample();
  // A session file (.ringcal) or else a dataset: what the start page's recent list and a drop
  // on the window open.
  bool OpenPath(const QString& path);
  // File > Close: back to the start page (asking first about unsaved changes).
  void CloseDataset();
  class QLabel* guidance() const {
    return guidance_;
  }
  bool showing_start_page() const;
  // The selected pose, as a row of pose_model() (the dataset's order, whatever the sorting).
  int CurrentPose() const;
  void SelectPose(int row);
  class StartPage* start_page() const {
    return start_page_;
  }
  // Solves on the worker thread (detecting first where needed); false when busy or nothing open.
  bool Calibrate();
  void CancelJob();
  // Session files (.ringcal): the dataset, the flags, the method and the last result.
  bool SaveSession(const QString& path);
  bool OpenSession(const QString& path);
  bool dirty() const { return dirty_; }
  // Asks what a session whose dataset is not found should open instead (the missing path in,
  // a folder or "" out); by default a question and a folder dialog.
  void SetDatasetLocator(std::function<QString(const QString&)> locate) {
    locate_dataset_ = std::move(locate);
  }
  // Writes the dataset as the workbench holds it (the poses' regions of interest included) to
  // dataset.yaml in its folder, for the command line; an existing one is kept as
  // dataset.yaml.bak first. File > Save dataset manifest asks before replacing one.
  bool SaveManifest();
  // Toggles the "use" flag of the selected pose (the Space key).
  void ToggleSelectedPose();
  // Opens the export dialog on the last result (non-modal); null without a result.
  class ExportDialog* OpenExportDialog();
  // Writes the HTML report of the last result (pipeline/report_html.h) on the worker thread;
  // false without a result or while a job runs. reportFinished says how it went.
  bool SaveReport(const QString& path);
  // The picture tabs, in their order.
  enum View : int { kImageView = 0, kOverlayView = 1, kLidarView = 2 };
  void ShowView(View view);

  // What the undo commands apply: a pose's use flag (and the table's box), a parameter set.
  void ApplyUse(const QString& id, bool use);
  void ApplyOptions(const pipeline::SessionOptions& options);
  QUndoStack* undo_stack() const { return undo_; }
  // The camera's region of interest of the pose at `row` (nullopt: the whole image), as the
  // Image tab's Draw region does: undoable; the pose is detected again inside it.
  void SetImageRoi(int row, const std::optional<ImageRoi>& roi);
  void ApplyImageRoi(const QString& id, const std::optional<ImageRoi>& roi);  // the undo steps'
  // Likewise the pose's lidar box (nullopt: the dataset's lidar.roi, if any), as the 3D view's
  // Pick target does.
  void SetLidarRoi(int row, const std::optional<LidarBox>& box);
  void ApplyLidarRoi(const QString& id, const std::optional<LidarBox>& box);
  class QToolButton* roi_button() const {
    return roi_button_;
  }
  class ParametersPanel* parameters() const {
    return parameters_;
  }

  PoseTableModel* pose_model() const { return pose_model_; }
  QTableView* pose_view() const { return pose_view_; }
  QLabel* image_view() const { return image_view_; }
  QLabel* overlay_view() const { return overlay_view_; }
  class PictureView* image_tab() const {
    return image_tab_;
  }
  class LidarView* lidar_view() const {
    return lidar_view_;
  }
  QPlainTextEdit* results_view() const { return results_; }
  class QLabel* result_warnings() const {
    return result_warnings_;
  }
  class ResidualChart* residual_chart() const {
    return chart_;
  }
  JobRunner* jobs() const { return jobs_; }
  const pipeline::Session* session() const { return session_.get(); }
  const std::optional<CalibrationResult>& last_result() const { return last_solve_.result; }

 signals:
  void errorReported(const QString& message);
  void detectionFinished();
  void calibrationFinished(bool ok);
  void reportFinished(bool ok);

 private:
  // px: the log dock's height under the views, when the window is built and when the layout
  // changes: a few lines of the log, the picture keeping the rest.
  static constexpr int kLogDockHeightPx = 120;
  void BuildPictureControls();
  // The Image tab's toggles named for what the target draws (the ring's or a chessboard's).
  void NamePictureControls(TargetType type);
  void BuildRegionControls();
  void BuildLidarRegionControls();
  void TakeSessionRois(Dataset* dataset);  // an opening session's regions, over the dataset's
  void SaveReportDialog();
  void BuildMenus(const std::vector<class QDockWidget*>& docks);
  // Widens `dock` to show `content` pixels of its widget's contents, up to max_percent of the
  // window's width; never narrows what the user made wider. The results dock fits the widest
  // line of `text` (the summary is a fixed-width table), the poses dock the table's columns
  // (sized to their contents).
  void FitDock(class QDockWidget* dock, class QAbstractScrollArea* area, int content,
               int max_percent);
  void FitResultsDock(const QString& text);
  QWidget* BuildResultsPane();  // the summary, its warnings and the residual chart
  void ShowWarnings(const QStringList& warnings);
  void FitPosesDock();
  // Below kNarrowWindowPx the results and parameters go under the pose list, so that the table,
  // the picture and the summary each keep their width; above it they stand right of the picture.
  // Done when the window crosses the width, and the docks fitted to their contents again when it
  // grows (else the picture takes all the new room).
  bool ArrangeDocks();  // true when the docks moved
  void resizeEvent(class QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;
  void ShowPose(int row);  // every view of the pose; each part below redraws one of them
  bool CanShowPose(int row) const;
  void ShowImage(int row);
  void ShowOverlay(int row);  // only while its tab is shown (it reads the pose's scans)
  void ShowLidar(int row);    // likewise
  void ShowResult();          // the results text, the chart and the table from last_solve_
  void Log(const QString& line);
  void ReportError(const QString& title, const QString& message);
  void OpenDatasetDialog();
  void OpenSessionDialog();
  void SaveManifestDialog();
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  // The end of every job: the views take the session back, the job's own end runs (`ended`; false
  // when it started the next job), then the edits queued while it ran are applied.
  void OnJobEnded(bool (MainWindow::*ended)(bool cancelled), bool cancelled);
  bool OnDetectEnded(bool cancelled);
  bool OnCalibrateEnded(bool cancelled);
  bool OnReportEnded(bool cancelled);
  void OnUseToggled(const QString& id, bool use);
  void QueueUse(const QString& id, bool use);
  void OnParametersEdited(const pipeline::SessionOptions& before,
                          const pipeline::SessionOptions& after, bool detection);
  // Applies the queued edits unless a job runs, then detects or solves again as they need
  // (unless start_job is false: after a cancelled job).
  void ApplyEdits(bool start_job = true);
  // Detects the poses not detected yet on the worker, then makes the thumbnails still missing.
  void StartDetect();
  void UpdateActions();
  void FillRecentMenu(class QMenu* menu);
  void StepPose(int step);  // the next (+1) or previous (-1) pose in the table's order
  void ShowHowTo();
  // What to do next, over the results: after detection, after calibration, or with nothing open.
  void Guide();
  // "NAME[*] — ringcal workbench": the dataset's folder or the session file's name.
  void SetTitle(const QString& name);
  // The running job's stage and fraction done, in the status bar's progress bar.
  void ShowStage(const QString& stage, double fraction);
  void closeEvent(QCloseEvent* event) override;
  // With unsaved changes: Save (true once saved), Discard (true) or Cancel (false).
  bool ConfirmDiscard();
  QString LocateDatasetDialog(const QString& missing);
  void SetDirty(bool dirty);

  std::unique_ptr<pipeline::Session> session_;
  pipeline::Session::SolveOutcome last_solve_;  // written by the worker, read after it ends
  QString report_path_, report_error_;          // the report job's file, and why it failed
  JobRunner* jobs_ = nullptr;
  PoseTableModel* pose_model_ = nullptr;
  QSortFilterProxyModel* pose_sort_ = nullptr;
  QTableView* pose_view_ = nullptr;
  QTabWidget* views_ = nullptr;
  QStackedWidget* pages_ = nullptr;  // the start page, or the views
  class StartPage* start_page_ = nullptr;
  bool opening_session_ = false;  // the session, not its dataset, goes on the recent list
  QLabel* image_view_ = nullptr;
  QLabel* overlay_view_ = nullptr;
  class PictureView* image_tab_ = nullptr;
  class PictureView* overlay_tab_ = nullptr;
  DetectionLayers layers_;
  std::vector<class QCheckBox*> layer_boxes_;  // the Image tab's toggles, as DetectionLayers
  pipeline::OverlayOptions overlay_options_;
  class LidarView* lidar_view_ = nullptr;
  int lidar_row_ = -1;              // the pose the 3D view shows
  std::vector<QImage> thumbnails_;  // written by the detection job, read after it ends
  QPlainTextEdit* results_ = nullptr;
  class QLabel* result_warnings_ = nullptr;  // wrapped, under the summary; hidden when none
  class QDockWidget* results_dock_ = nullptr;
  class QDockWidget* poses_dock_ = nullptr;
  class QDockWidget* parameters_dock_ = nullptr;
  class QDockWidget* log_dock_ = nullptr;
  QSplitter* results_split_ = nullptr;  // the summary over the chart, or beside it
  bool narrow_layout_ = false;          // the results under the poses (ArrangeDocks)
  class ResidualChart* chart_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QAction* calibrate_action_ = nullptr;
  QAction* export_action_ = nullptr;  // enabled with a result, as is the report's
  QAction* report_action_ = nullptr;
  class QLabel* guidance_ = nullptr;
  // Flags, regions and parameters edited while a job ran: applied when it ends (the session is
  // the worker's until then), and what they need done again then.
  SessionEdits edits_;
  // The regions of interest of a session opening (pose id to region), put on its dataset.
  std::map<std::string, std::optional<ImageRoi>> session_image_rois_;
  std::map<std::string, std::optional<LidarBox>> session_lidar_rois_;
  class QToolButton* roi_button_ = nullptr;
  bool solve_after_detect_ = false;  // a detection edit after a calibration: solve again
  class ParametersPanel* parameters_ = nullptr;
  QUndoStack* undo_ = nullptr;
  bool dirty_ = false;
  int overlay_row_ = -1;          // the pose the overlay tab shows
  bool calibrated_once_ = false;  // flag changes re-solve only once the user has calibrated
  // Close asked for while a job ran: the job was cancelled, the dataset closes when it ends.
  bool close_when_job_ends_ = false;
  QString session_path_;
  std::function<QString(const QString&)> locate_dataset_;
  int log_listener_ = -1;
};

}  // namespace ringcal::ui
