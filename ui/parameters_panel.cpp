#include "parameters_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <initializer_list>

namespace ringcal::ui {

namespace {

QDoubleSpinBox* Spin(double lo, double hi, double step, int decimals, const QString& suffix) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);  // one edit when the user is done typing, not one per key
  return s;
}

}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("parametersPanel");
  model_ = new QComboBox;
  model_->setObjectName("cameraModel");
  model_->addItem(tr("given (intrinsics file)"), "given");
  model_->addItem(tr("joint, target and lidar"), "joint");
  model_->addItem(tr("two-focal, from the target"), "two-focal");
  model_->addItem(tr("one-focal, from the target"), "one-focal");
  principal_point_ = new QComboBox;
  principal_point_->addItem(tr("the file's, else free"),
                            static_cast<int>(pipeline::PrincipalPoint::kAuto));
  principal_point_->addItem(tr("free"), static_cast<int>(pipeline::PrincipalPoint::kFree));
  principal_point_->addItem(tr("image centre"),
                            static_cast<int>(pipeline::PrincipalPoint::kCentre));
  principal_point_->addItem(tr("the file's"), static_cast<int>(pipeline::PrincipalPoint::kGiven));
  edge_coverage_ = Spin(0.1, 1.0, 0.05, 2, "");
  edge_rms_ = Spin(0.1, 5.0, 0.1, 2, tr(" px"));
  radii_misfit_ = Spin(0, 20, 0.5, 1, tr(" %"));
  radii_misfit_->setSpecialValueText(tr("no check"));
  radii_misfit_->setToolTip(
      tr("How far the ring's inner edge, measured on the plane its outer edge gives, may be from "
         "the manifest's inner radius before the pose is refused (a wrong radius in the "
         "manifest)"));
  min_layers_ = new QSpinBox;
  min_layers_->setObjectName("minLayers");
  min_layers_->setRange(2, 128);
  min_layers_->setKeyboardTracking(false);
  radius_misfit_ = Spin(1, 200, 1, 0, tr(" mm"));
  border_rms_ = Spin(1, 200, 1, 0, tr(" mm"));
  method_ = new QComboBox;
  method_->setObjectName("method");
  method_->addItem(tr("robust refinement"), "refine");
  method_->addItem(tr("Arun's closed form only"), "arun");
  method_->addItem(tr("PCL ICP (reference)"), "icp");
  leave_one_out_ = new QCheckBox(tr("leave-one-out influence"));
  outlier_floor_ = Spin(1, 500, 5, 0, tr(" mm"));

  auto* camera = new QGroupBox(tr("Camera"));
  auto* cf = new QFormLayout(camera);
  cf->addRow(tr("Intrinsics"), model_);
  cf->addRow(tr("Principal point"), principal_point_);
  cf->addRow(tr("Min. edge coverage"), edge_coverage_);
  cf->addRow(tr("Max. edge RMS"), edge_rms_);
  cf->addRow(tr("Max. radii misfit"), radii_misfit_);
  auto* lidar = new QGroupBox(tr("Lidar"));
  auto* lf = new QFormLayout(lidar);
  lf->addRow(tr("Min. layers on the hole"), min_layers_);
  lf->addRow(tr("Max. radius misfit"), radius_misfit_);
  lf->addRow(tr("Max. border RMS"), border_rms_);
  auto* solver = new QGroupBox(tr("Solver"));
  auto* sf = new QFormLayout(solver);
  sf->addRow(tr("Method"), method_);
  sf->addRow(tr("Outlier floor"), outlier_floor_);
  sf->addRow(leave_one_out_);
  reset_ = new QPushButton(tr("Reset to defaults"));
  reset_->setObjectName("resetParameters");
  connect(reset_, &QPushButton::clicked, this, [this] { ResetToDefaults(); });
  auto* layout = new QVBoxLayout(this);
  for (QGroupBox* g : {camera, lidar, solver}) layout->addWidget(g);
  layout->addWidget(reset_, 0, Qt::AlignRight);
  layout->addStretch(1);
  for (QFormLayout* form : {cf, lf, sf})
    for (int row = 0; row < form->rowCount(); ++row) {
      QLayoutItem* label = form->itemAt(row, QFormLayout::LabelRole);
      QLayoutItem* field = form->itemAt(row, QFormLayout::FieldRole);
      if (!field) field = form->itemAt(row, QFormLayout::SpanningRole);
      if (!field || !field->widget()) continue;
      auto* text = label ? qobject_cast<QLabel*>(label->widget()) : nullptr;
      labelled_.emplace_back(field->widget(), text ? text->text() : leave_one_out_->text());
      field->widget()->setProperty("baseToolTip", field->widget()->toolTip());
    }

  auto detection = [this] { Read(true); };
  auto solve = [this] { Read(false); };
  connect(model_, qOverload<int>(&QComboBox::currentIndexChanged), this, detection);
  connect(principal_point_, qOverload<int>(&QComboBox::currentIndexChanged), this, detection);
  for (QDoubleSpinBox* s : {edge_coverage_, edge_rms_, radii_misfit_, radius_misfit_, border_rms_})
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, detection);
  connect(min_layers_, qOverload<int>(&QSpinBox::valueChanged), this, detection);
  connect(method_, qOverload<int>(&QComboBox::currentIndexChanged), this, solve);
  connect(outlier_floor_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, solve);
  connect(leave_one_out_, &QCheckBox::toggled, this, solve);
  SetOptions({});
}

void ParametersPanel::SetOptions(const pipeline::SessionOptions& o) {
  options_ = o;
  showing_ = true;
  const QString model = o.camera_model ? QString::fromStdString(ToString(*o.camera_model)) : "";
  model_->setCurrentIndex(std::max(0, model_->findData(model.isEmpty() ? "given" : model)));
  principal_point_->setCurrentIndex(
      std::max(0, principal_point_->findData(static_cast<int>(o.principal_point))));
  edge_coverage_->setValue(o.camera.min_edge_coverage);
  edge_rms_->setValue(o.camera.max_edge_rms_px);
  radii_misfit_->setValue(100 * o.camera.max_inner_radius_misfit);
  min_layers_->setValue(o.lidar.min_layers_on_hole);
  radius_misfit_->setValue(1000 * o.lidar.max_radius_misfit);
  border_rms_->setValue(1000 * o.lidar.max_border_rms);
  method_->setCurrentIndex(
      std::max(0, method_->findData(QString::fromStdString(extrinsic::ToString(o.solver.method)))));
  outlier_floor_->setValue(1000 * o.solver.outlier_floor);
  leave_one_out_->setChecked(o.solver.leave_one_out);
  showing_ = false;
  MarkNonDefault();
}

void ParametersPanel::SetDefaults(const pipeline::SessionOptions& defaults) {
  defaults_ = defaults;
  MarkNonDefault();
}

bool ParametersPanel::ResetToDefaults() {
  if (NonDefault().isEmpty()) return false;
  const pipeline::SessionOptions before = options_;
  // The detections depend on every value but the solver's.
  int solver_changes = 0;
  for (QWidget* w : std::initializer_list<QWidget*>{method_, outlier_floor_, leave_one_out_})
    solver_changes += w->property("nonDefault").toBool();
  const bool detection = NonDefault().size() > solver_changes;
  SetOptions(defaults_);
  emit edited(before, options_, detection);
  return true;
}

QStringList ParametersPanel::NonDefault() const {
  QStringList names;
  for (const auto& [widget, label] : labelled_)
    if (widget->property("nonDefault").toBool()) names << label;
  return names;
}

void ParametersPanel::MarkNonDefault() {
  const pipeline::SessionOptions& o = options_;
  const pipeline::SessionOptions& d = defaults_;
  // Values go through spin boxes scaled to mm or %, so equal is to far below their last digit.
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * (1 + std::abs(b)); };
  auto mark = [](QWidget* w, bool changed, const QString& default_text) {
    QFont f = w->font();
    f.setBold(changed);
    w->setFont(f);
    w->setProperty("nonDefault", changed);
    const QString base = w->property("baseToolTip").toString();
    const QString note = changed ? tr("Changed; the default is %1").arg(default_text) : QString();
    w->setToolTip(base.isEmpty() || note.isEmpty() ? base + note : base + "\n\n" + note);
  };
  auto text = [](QDoubleSpinBox* s, double shown) { return s->textFromValue(shown) + s->suffix(); };
  mark(model_, o.camera_model != d.camera_model,
       d.camera_model ? QString::fromStdString(ToString(*d.camera_model)) : tr("the dataset's"));
  mark(principal_point_, o.principal_point != d.principal_point,
       QString::fromStdString(ToString(d.principal_point)));
  mark(edge_coverage_, differs(o.camera.min_edge_coverage, d.camera.min_edge_coverage),
       text(edge_coverage_, d.camera.min_edge_coverage));
  mark(edge_rms_, differs(o.camera.max_edge_rms_px, d.camera.max_edge_rms_px),
       text(edge_rms_, d.camera.max_edge_rms_px));
  mark(radii_misfit_, differs(o.camera.max_inner_radius_misfit, d.camera.max_inner_radius_misfit),
       text(radii_misfit_, 100 * d.camera.max_inner_radius_misfit));
  mark(min_layers_, o.lidar.min_layers_on_hole != d.lidar.min_layers_on_hole,
       QString::number(d.lidar.min_layers_on_hole));
  mark(radius_misfit_, differs(o.lidar.max_radius_misfit, d.lidar.max_radius_misfit),
       text(radius_misfit_, 1000 * d.lidar.max_radius_misfit));
  mark(border_rms_, differs(o.lidar.max_border_rms, d.lidar.max_border_rms),
       text(border_rms_, 1000 * d.lidar.max_border_rms));
  mark(method_, o.solver.method != d.solver.method,
       QString::fromStdString(extrinsic::ToString(d.solver.method)));
  mark(outlier_floor_, differs(o.solver.outlier_floor, d.solver.outlier_floor),
       text(outlier_floor_, 1000 * d.solver.outlier_floor));
  mark(leave_one_out_, o.solver.leave_one_out != d.solver.leave_one_out,
       d.solver.leave_one_out ? tr("on") : tr("off"));
  const QStringList changed = NonDefault();
  reset_->setEnabled(!changed.isEmpty());
  reset_->setToolTip(changed.isEmpty() ? tr("Every value is its default")
                                       : tr("Back to the defaults: %1").arg(changed.join(", ")));
}

void ParametersPanel::Read(bool detection) {
  if (showing_) return;
  const pipeline::SessionOptions before = options_;
  pipeline::SessionOptions& o = options_;
  o.camera_model = IntrinsicsSourceFromString(model_->currentData().toString().toStdString());
  o.principal_point =
      static_cast<pipeline::PrincipalPoint>(principal_point_->currentData().toInt());
  o.camera.min_edge_coverage = edge_coverage_->value();
  o.camera.max_edge_rms_px = edge_rms_->value();
  o.camera.max_inner_radius_misfit = radii_misfit_->value() / 100;
  o.lidar.min_layers_on_hole = min_layers_->value();
  o.lidar.max_radius_misfit = radius_misfit_->value() / 1000;
  o.lidar.max_border_rms = border_rms_->value() / 1000;
  if (auto m = extrinsic::MethodFromString(method_->currentData().toString().toStdString()))
    o.solver.method = *m;
  o.solver.outlier_floor = outlier_floor_->value() / 1000;
  o.solver.leave_one_out = leave_one_out_->isChecked();
  MarkNonDefault();
  emit edited(before, options_, detection);
}

}  // namespace ringcal::ui
