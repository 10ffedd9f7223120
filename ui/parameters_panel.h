// The Parameters dock: the detection and solver options a user may want to turn, in a form.
// Every edit is reported with the whole option set and whether the detections depend on it
// (then the poses are detected again) or only the solve (then it is only solved again).
#pragma once

#include <QStringList>
#include <QWidget>
#include <utility>
#include <vector>

#include "pipeline/session.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace ringcal::ui {

class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(QWidget* parent = nullptr);
  // Shows `options` without reporting a change.
  void SetOptions(const pipeline::SessionOptions& options);
  pipeline::SessionOptions options() const { return options_; }
  // The values a dataset starts with (its camera model among them): a value that differs is
  // shown bold with the default in its tooltip, and Reset to defaults goes back to them.
  void SetDefaults(const pipeline::SessionOptions& defaults);
  const pipeline::SessionOptions& defaults() const { return defaults_; }
  // The edits since the defaults, as one edit (undoable like any other); false when none.
  bool ResetToDefaults();
  // The widgets whose value is not the default (named by their form labels), for tests and the
  // reset button's tooltip.
  QStringList NonDefault() const;

 signals:
  void edited(const pipeline::SessionOptions& before, const pipeline::SessionOptions& after,
              bool detection);

 private:
  void Read(bool detection);
  void MarkNonDefault();

  pipeline::SessionOptions options_, defaults_;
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
  QPushButton* reset_ = nullptr;
  // Each value's widget with its form label's text, and whether it is at its default.
  std::vector<std::pair<QWidget*, QString>> labelled_;
};

}  // namespace ringcal::ui
