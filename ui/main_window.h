// The workbench's main window: the pose list, the selected pose's image and the log.
#pragma once

#include <QMainWindow>
#include <QString>

class QLabel;
class QPlainTextEdit;
class QTableView;

namespace ringcal::ui {

class PoseTableModel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  // Opens a dataset folder or manifest. On failure shows a dialog naming the file and the
  // reason, keeps whatever was open before, and returns false.
  bool OpenDataset(const QString& path);
  // Opens the sample dataset bundled with ringcal (resources/sample); false when it is missing.
  bool OpenSample();

  PoseTableModel* pose_model() const { return pose_model_; }
  QTableView* pose_view() const { return pose_view_; }
  QLabel* image_view() const { return image_view_; }

 signals:
  void errorReported(const QString& message);

 private:
  void ShowPose(int row);
  void Log(const QString& line);
  void ReportError(const QString& title, const QString& message);
  void OpenDatasetDialog();

  PoseTableModel* pose_model_ = nullptr;
  QTableView* pose_view_ = nullptr;
  QLabel* image_view_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
};

}  // namespace ringcal::ui
