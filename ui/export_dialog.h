// The export dialog: every format of the contract with its frames and direction spelled out, the
// frame names, the inverse option and a preview of the text that will be written.
#pragma once

#include <QDialog>

#include "domain/result.h"
#include "io/exports.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace ringcal::ui {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  ExportDialog(const CalibrationResult& result, QWidget* parent = nullptr);

  void SetFormat(ExportFormat format);
  QString Preview() const;
  // Writes the chosen export to `path`; false (with a dialog) on failure.
  bool SaveTo(const QString& path);

 private:
  void Update();
  ExportFormat Format() const;
  ExportOptions Options() const;

  CalibrationResult result_;
  QComboBox* format_ = nullptr;
  QLabel* description_ = nullptr;
  QLineEdit* camera_frame_ = nullptr;
  QLineEdit* lidar_frame_ = nullptr;
  QCheckBox* inverse_ = nullptr;
  QPlainTextEdit* preview_ = nullptr;
};

}  // namespace ringcal::ui
