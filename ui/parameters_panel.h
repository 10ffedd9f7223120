// The Parameters dock: the detection and solver options a user may want to turn, in a form.
// Every edit is reported with the whole option set and whether the detections depend on it
// (then the poses are detected again) or only the solve (then it is only solved again).
#pragma once

#include <QWidget>

#include "pipeline/session.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace ringcal::ui {

class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(QWidget* parent = nullptr);
  // Shows `options` without reporting a change.
  void SetOptions(const pipeline::SessionOptions& options);
  pipeline::SessionOptions options() const { return options_; }

 signals:
  void edited(const pipeline::SessionOptions& before, const pipeline::SessionOptions& after,
              bool detection);

 private:
  void Read(bool detection);

  pipeline::SessionOptions options_;
  bool showing_ = false;
  QComboBox* model_ = nullptr;
  QComboBox* principal_point_ = nullptr;
  QDoubleSpinBox* edge_coverage_ = nullptr;
  QDoubleSpinBox* edge_rms_ = nullptr;
  QDoubleSpinBox* radii_misfit_ = nullptr;
  QSpinBox* min_layers_ = nullptr;
  QDoubleSpinBox* radius_misfit_ = nullptr;
  QDoubleSpinBox* border_rms_ = nullptr;
  QComboBox* method_ = nullptr;
  QCheckBox* leave_one_out_ = nullptr;
  QDoubleSpinBox* outlier_floor_ = nullptr;
};

}  // namespace ringcal::ui
