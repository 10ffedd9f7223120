// The Parameters dock: every parameter of the registry (pipeline/parameters.h) in a form, with
// its range, unit and help as the registry says them. Every edit is reported with the whole option
// set and whether the detections depend on it (then the poses are detected again) or only the
// solve (then it is only solved again).
#pragma once

#include <QStringList>
#include <QWidget>
#include <string>
#include <vector>

#include "pipeline/parameters.h"

class QLabel;
class QPushButton;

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
  // The parameters whose value is not the default (named by their form labels), for tests and
  // the reset button's tooltip.
  QStringList NonDefault() const;
  // The widget that edits a parameter (its objectName is the key); nullptr for an unknown key.
  QWidget* Field(const std::string& key) const;

 signals:
  void edited(const pipeline::SessionOptions& before, const pipeline::SessionOptions& after,
              bool detection);

 private:
  struct Row {
    const pipeline::Parameter* parameter = nullptr;
    QWidget* field = nullptr;
    QString base_tooltip;
  };
  void Read(const Row& row);
  void Show(const Row& row, const ParameterValue& value);
  ParameterValue Value(const Row& row) const;
  // The value as the panel shows it, with its unit or its choice's label.
  QString Text(const Row& row, const ParameterValue& value) const;
  void MarkNonDefault();
  void EnableDependent();

  pipeline::SessionOptions options_, defaults_;
  bool showing_ = false;
  std::vector<Row> rows_;
  QPushButton* reset_ = nullptr;
};

}  // namespace ringcal::ui
