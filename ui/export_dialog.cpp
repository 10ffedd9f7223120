#include "export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/log.h"

namespace ringcal::ui {

ExportDialog::ExportDialog(const CalibrationResult& result, QWidget* parent)
    : QDialog(parent), result_(result) {
  setWindowTitle(tr("Export the transform"));
  resize(760, 520);
  format_ = new QComboBox;
  for (ExportFormat f : AllExportFormats())
    format_->addItem(QString::fromStdString(ToString(f)), static_cast<int>(f));
  description_ = new QLabel;
  description_->setWordWrap(true);
  const ExportOptions defaults;
  camera_frame_ = new QLineEdit(QString::fromStdString(defaults.camera_frame));
  lidar_frame_ = new QLineEdit(QString::fromStdString(defaults.lidar_frame));
  inverse_ = new QCheckBox(tr("publish the camera as child of the lidar (T_lidar_camera)"));
  preview_ = new QPlainTextEdit;
  preview_->setReadOnly(true);
  preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
  preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));

  auto* form = new QFormLayout;
  form->addRow(tr("Format"), format_);
  form->addRow(tr("Holds"), description_);
  form->addRow(tr("Camera frame"), camera_frame_);
  form->addRow(tr("Lidar frame"), lidar_frame_);
  form->addRow(QString(), inverse_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::Save), &QPushButton::clicked, this, [this] {
    const QString name = QString::fromStdString(DefaultExportFileName(Format()));
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the export"), name);
    if (!path.isEmpty() && SaveTo(path)) accept();
  });
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(preview_, 1);
  layout->addWidget(buttons);
  for (QLineEdit* e : {camera_frame_, lidar_frame_})
    connect(e, &QLineEdit::textChanged, this, &ExportDialog::Update);
  connect(inverse_, &QCheckBox::toggled, this, &ExportDialog::Update);
  connect(format_, qOverload<int>(&QComboBox::currentIndexChanged), this, &ExportDialog::Update);
  Update();
}

ExportFormat ExportDialog::Format() const {
  return static_cast<ExportFormat>(format_->currentData().toInt());
}

ExportOptions ExportDialog::Options() const {
  ExportOptions o;
  o.camera_frame = camera_frame_->text().toStdString();
  o.lidar_frame = lidar_frame_->text().toStdString();
  o.inverse = inverse_->isChecked();
  return o;
}

void ExportDialog::SetFormat(ExportFormat format) {
  format_->setCurrentIndex(format_->findData(static_cast<int>(format)));
}

void ExportDialog::Update() {
  const ExportFormat f = Format();
  description_->setText(QString::fromStdString(DescribeExport(f)));
  inverse_->setEnabled(f == ExportFormat::kRos || f == ExportFormat::kUrdf);
  auto text = ExportToText(f, result_, Options());
  preview_->setPlainText(text
                             ? QString::fromStdString(*text)
                             : tr("Cannot export: %1").arg(QString::fromStdString(text.message())));
}

QString ExportDialog::Preview() const {
  return preview_->toPlainText();
}

bool ExportDialog::SaveTo(const QString& path) {
  const Status s = WriteExport(Format(), result_, path.toStdString(), Options());
  if (!s.ok()) {
    QMessageBox::warning(this, tr("Export failed"), QString::fromStdString(s.message()));
    return false;
  }
  LogInfo("exported " + ToString(Format()) + " to " + path.toStdString());
  return true;
}

}  // namespace ringcal::ui
