#include "parameters_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>
#include <map>

namespace ringcal::ui {

namespace {

using pipeline::Parameter;
using pipeline::ParameterType;

QWidget* MakeField(const Parameter& p) {
  QWidget* field = nullptr;
  switch (p.type) {
    case ParameterType::kReal: {
      auto* s = new QDoubleSpinBox;
      s->setDecimals(p.decimals);
      s->setRange(p.min * p.display_scale, p.max * p.display_scale);
      s->setSingleStep(p.step);
      if (!p.display_unit.empty()) s->setSuffix(QString(" ") + p.display_unit.c_str());
      if (p.min == 0 && !p.zero_means.empty())
        s->setSpecialValueText(QString::fromStdString(p.zero_means));
      s->setKeyboardTracking(false);  // one edit when the user is done typing, not one per key
      field = s;
      break;
    }
    case ParameterType::kInteger: {
      auto* s = new QSpinBox;
      s->setRange(static_cast<int>(p.min), static_cast<int>(std::min<double>(p.max, INT_MAX)));
      s->setKeyboardTracking(false);
      field = s;
      break;
    }
    case ParameterType::kBool:
      field = new QCheckBox(QString::fromStdString(p.label));
      break;
    case ParameterType::kChoice: {
      auto* c = new QComboBox;
      for (const pipeline::ParameterChoice& choice : p.choices)
        c->addItem(QString::fromStdString(choice.label.empty() ? choice.value : choice.label),
                   QString::fromStdString(choice.value));
      field = c;
      break;
    }
  }
  field->setObjectName(QString::fromStdString(p.key));
  field->setToolTip(QString::fromStdString(p.help));
  return field;
}

}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("parametersPanel");
  auto* layout = new QVBoxLayout(this);
  std::map<std::string, QFormLayout*> groups;
  for (const Parameter& p : pipeline::Parameters()) {
    QFormLayout*& form = groups[p.group];
    if (!form) {
      auto* box = new QGroupBox(QString::fromStdString(p.group));
      form = new QFormLayout(box);
      layout->addWidget(box);
    }
    Row row;
    row.parameter = &p;
    row.field = MakeField(p);
    row.base_tooltip = row.field->toolTip();
    if (p.type == ParameterType::kBool)
      form->addRow(row.field);
    else
      form->addRow(QString::fromStdString(p.label), row.field);
    rows_.push_back(row);
  }
  reset_ = new QPushButton(tr("Reset to defaults"));
  reset_->setObjectName("resetParameters");
  connect(reset_, &QPushButton::clicked, this, [this] { ResetToDefaults(); });
  layout->addWidget(reset_, 0, Qt::AlignRight);
  layout->addStretch(1);

  for (const Row& row : rows_) {
    auto read = [this, row] { Read(row); };
    if (auto* s = qobject_cast<QDoubleSpinBox*>(row.field))
      connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, read);
    else if (auto* i = qobject_cast<QSpinBox*>(row.field))
      connect(i, qOverload<int>(&QSpinBox::valueChanged), this, read);
    else if (auto* b = qobject_cast<QCheckBox*>(row.field))
      connect(b, &QCheckBox::toggled, this, read);
    else if (auto* c = qobject_cast<QComboBox*>(row.field))
      connect(c, qOverload<int>(&QComboBox::currentIndexChanged), this, read);
  }
  SetOptions({});
}

QWidget* ParametersPanel::Field(const std::string& key) const {
  for (const Row& row : rows_)
    if (row.parameter->key == key) return row.field;
  return nullptr;
}

void ParametersPanel::Show(const Row& row, const ParameterValue& value) {
  const Parameter& p = *row.parameter;
  if (auto* s = qobject_cast<QDoubleSpinBox*>(row.field))
    s->setValue(std::get<double>(value) * p.display_scale);
  else if (auto* i = qobject_cast<QSpinBox*>(row.field))
    i->setValue(static_cast<int>(std::get<double>(value)));
  else if (auto* b = qobject_cast<QCheckBox*>(row.field))
    b->setChecked(std::get<bool>(value));
  else if (auto* c = qobject_cast<QComboBox*>(row.field))
    c->setCurrentIndex(
        std::max(0, c->findData(QString::fromStdString(std::get<std::string>(value)))));
}

ParameterValue ParametersPanel::Value(const Row& row) const {
  const Parameter& p = *row.parameter;
  if (auto* s = qobject_cast<QDoubleSpinBox*>(row.field)) return s->value() / p.display_scale;
  if (auto* i = qobject_cast<QSpinBox*>(row.field)) return static_cast<double>(i->value());
  if (auto* b = qobject_cast<QCheckBox*>(row.field)) return b->isChecked();
  return qobject_cast<QComboBox*>(row.field)->currentData().toString().toStdString();
}

QString ParametersPanel::Text(const Row& row, const ParameterValue& value) const {
  const Parameter& p = *row.parameter;
  if (auto* s = qobject_cast<QDoubleSpinBox*>(row.field)) {
    const double shown = std::get<double>(value) * p.display_scale;
    if (shown == s->minimum() && !s->specialValueText().isEmpty()) return s->specialValueText();
    return s->textFromValue(shown) + s->suffix();
  }
  if (std::holds_alternative<bool>(value)) return std::get<bool>(value) ? tr("on") : tr("off");
  if (auto* c = qobject_cast<QComboBox*>(row.field)) {
    const int index = c->findData(QString::fromStdString(std::get<std::string>(value)));
    return index < 0 ? QString() : c->itemText(index);
  }
  return QString::fromStdString(p.Format(value));
}

void ParametersPanel::SetOptions(const pipeline::SessionOptions& o) {
  options_ = o;
  showing_ = true;
  for (const Row& row : rows_) Show(row, row.parameter->Get(o));
  showing_ = false;
  EnableDependent();
  MarkNonDefault();
}

void ParametersPanel::SetDefaults(const pipeline::SessionOptions& defaults) {
  defaults_ = defaults;
  MarkNonDefault();
}

bool ParametersPanel::ResetToDefaults() {
  if (NonDefault().isEmpty()) return false;
  const pipeline::SessionOptions before = options_;
  bool detection = false;  // whether the detections depend on any of the values reset
  for (const Row& row : rows_)
    detection = detection || (row.parameter->effect == pipeline::ParameterEffect::kDetection &&
                              row.field->property("nonDefault").toBool());
  SetOptions(defaults_);
  emit edited(before, options_, detection);
  return true;
}

QStringList ParametersPanel::NonDefault() const {
  QStringList names;
  for (const Row& row : rows_)
    if (row.field->property("nonDefault").toBool())
      names << QString::fromStdString(row.parameter->label);
  return names;
}

void ParametersPanel::MarkNonDefault() {
  for (const Row& row : rows_) {
    const ParameterValue value = row.parameter->Get(options_);
    const ParameterValue fallback = row.parameter->Get(defaults_);
    const bool changed = !pipeline::SameParameterValue(value, fallback);
    QFont f = row.field->font();
    f.setBold(changed);
    row.field->setFont(f);
    row.field->setProperty("nonDefault", changed);
    const QString note = changed ? tr("Changed; the default is %1").arg(Text(row, fallback)) : "";
    row.field->setToolTip(note.isEmpty() ? row.base_tooltip : row.base_tooltip + "\n\n" + note);
  }
  const QStringList changed = NonDefault();
  reset_->setEnabled(!changed.isEmpty());
  reset_->setToolTip(changed.isEmpty() ? tr("Every value is its default")
                                       : tr("Back to the defaults: %1").arg(changed.join(", ")));
}

void ParametersPanel::EnableDependent() {
  for (const Row& row : rows_) {
    const Parameter& p = *row.parameter;
    if (p.applies_when_key.empty()) continue;
    const Parameter* on = pipeline::FindParameter(p.applies_when_key);
    row.field->setEnabled(on && on->Format(on->Get(options_)) == p.applies_when_value);
  }
}

void ParametersPanel::Read(const Row& row) {
  if (showing_) return;
  const pipeline::SessionOptions before = options_;
  // The widgets hold only values in the registry's range, so Set takes every one of them.
  if (!row.parameter->Set(Value(row), &options_).ok()) return;
  EnableDependent();
  MarkNonDefault();
  emit edited(before, options_, row.parameter->effect == pipeline::ParameterEffect::kDetection);
}

}  // namespace ringcal::ui
