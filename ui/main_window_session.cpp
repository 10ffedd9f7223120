// The workbench's session files (.ringcal), the dataset's manifest written back, and the
// unsaved-changes guard.
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSettings>

#include "job_runner.h"
#include "main_window.h"
#include "parameters_panel.h"
#include "pipeline/session_file.h"
#include "pipeline/summary_text.h"
#include "pose_table_model.h"
#include "start_page.h"

namespace ringcal::ui {

bool MainWindow::ConfirmDiscard() {
  if (!dirty_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("The session has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  QString path = session_path_;
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, tr("Save the session"), "calibration.ringcal");
  return !path.isEmpty() && SaveSession(path);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!ConfirmDiscard()) {
    event->ignore();
    return;
  }
  QSettings settings("ringcal", "workbench");
  settings.setValue("geometry", saveGeometry());
  settings.setValue("state", saveState());
  event->accept();
}

void MainWindow::SetDirty(bool dirty) {
  dirty_ = dirty;
  setWindowModified(dirty);
}

bool MainWindow::SaveSession(const QString& path) {
  if (!session_) return false;
  pipeline::SessionFile f;
  f.dataset = session_->dataset().root;
  // What the user sees: the session with the edits still queued for the running job (the panel
  // shows the parameters edited already).
  f.rejected = session_->rejected();
  for (const PoseEntry& p : session_->dataset().poses) {
    f.image_rois[p.id] = p.image_roi;
    f.lidar_rois[p.id] = p.lidar_roi;
    if (const bool* use = edits_.Queued<bool>(UseKey(p.id))) {
      if (*use)
        f.rejected.erase(p.id);
      else if (!f.rejected.count(p.id))
        f.rejected[p.id] = pipeline::kRejectedByOperator;
    }
    if (const auto* roi = edits_.Queued<std::optional<ImageRoi>>(ImageRoiKey(p.id)))
      f.image_rois[p.id] = *roi;
    if (const auto* box = edits_.Queued<std::optional<LidarBox>>(LidarRoiKey(p.id)))
      f.lidar_rois[p.id] = *box;
  }
  f.options = parameters_->options();
  f.result = last_solve_.result;
  if (last_solve_.result) f.summary = last_solve_.summary;
  const Status s = pipeline::WriteSessionFile(f, path.toStdString());
  if (!s.ok()) {
    ReportError(tr("Cannot save the session"), QString::fromStdString(s.message()));
    return false;
  }
  session_path_ = path;
  SetDirty(false);
  Log(tr("session saved to %1").arg(path));
  return true;
}

bool MainWindow::SaveManifest() {
  if (!session_) return false;
  const std::filesystem::path manifest = session_->dataset().root / kManifestName;
  std::error_code ec;
  if (std::filesystem::exists(manifest, ec)) {
    // The manifest as it was stays beside the new one.
    std::filesystem::copy_file(manifest, manifest.string() + ".bak",
                               std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) {
      ReportError(tr("Cannot save the manifest"),
                  tr("%1: cannot keep a copy of it as %1.bak (%2); the manifest is left as it is")
                      .arg(QString::fromStdString(manifest.string()),
                           QString::fromStdString(ec.message())));
      return false;
    }
  }
  const Status s = WriteDatasetManifest(session_->dataset(), manifest);
  if (!s.ok()) {
    ReportError(tr("Cannot save the manifest"), QString::fromStdString(s.message()));
    return false;
  }
  Log(tr("manifest saved to %1 (with the poses' regions)")
          .arg(QString::fromStdString(manifest.string())));
  return true;
}

void MainWindow::SaveManifestDialog() {
  if (!session_) return;
  const QString manifest =
      QString::fromStdString((session_->dataset().root / kManifestName).string());
  if (QFileInfo::exists(manifest)) {
    const auto answer = QMessageBox::question(
        this, tr("Replace the manifest?"),
        tr("%1 exists. Replace it with the dataset as the workbench holds it, the regions drawn "
           "included? The file as it is now is kept as dataset.yaml.bak; its comments and any "
           "keys ringcal does not read are not carried over.")
            .arg(manifest));
    if (answer != QMessageBox::Yes) return;
  }
  SaveManifest();
}

bool MainWindow::OpenSession(const QString& path) {
  if (jobs_->busy()) {
    ReportError(tr("Busy"), tr("Wait for the running job to end, or cancel it, first."));
    return false;
  }
  auto f = pipeline::ReadSessionFile(path.toStdString());
  if (!f) {
    ReportError(tr("Cannot open the session"), QString::fromStdString(f.message()));
    return false;
  }
  if (!ConfirmDiscard()) return false;
  // Neither beside the session file as saved nor where it was: the user says where it is now.
  bool moved = false;
  std::error_code ec;
  if (!std::filesystem::exists(f->dataset, ec)) {
    const QString missing = QString::fromStdString(f->dataset.string());
    const QString found = locate_dataset_ ? locate_dataset_(missing) : LocateDatasetDialog(missing);
    if (found.isEmpty()) {
      Log(tr("session %1 not opened: its dataset %2 is not there").arg(path, missing));
      return false;
    }
    f->dataset = found.toStdString();
    moved = true;
  }
  parameters_->SetOptions(f->options);
  session_image_rois_ = f->image_rois;
  session_lidar_rois_ = f->lidar_rois;
  opening_session_ = true;
  const bool opened = OpenDataset(QString::fromStdString(f->dataset.string()));
  opening_session_ = false;
  session_image_rois_.clear();  // taken by the dataset opened, or left with the one that failed
  session_lidar_rois_.clear();
  if (!opened) return false;
  AddRecentPath(path);
  SetTitle(QFileInfo(path).fileName());
  if (session_) {
    // Only rejected_, which the detection worker never touches.
    std::vector<std::string> warnings;
    pipeline::RejectAsSaved(f->rejected, &*session_, &warnings);
    for (const std::string& w : warnings) Log(tr("warning: %1").arg(QString::fromStdString(w)));
    for (const auto& [id, reason] : session_->rejected()) pose_model_->SetRejected(id, true);
  }
  last_solve_ = {};
  last_solve_.result = f->result;
  calibrated_once_ = f->result.has_value();
  // The summary as saved (verdicts, leave-one-out shifts, warnings), or rebuilt from the result.
  if (auto summary = pipeline::SavedSummary(*f)) {
    last_solve_.summary = std::move(*summary);
    ShowResult();
  }
  session_path_ = path;
  SetDirty(moved);  // the dataset's new place is saved with the session
  UpdateActions();
  if (moved)
    Log(tr("the session's dataset is now %1; save the session to keep it")
            .arg(QString::fromStdString(f->dataset.string())));
  return true;
}

QString MainWindow::LocateDatasetDialog(const QString& missing) {
  const auto answer = QMessageBox::question(
      this, tr("Where is the dataset?"),
      tr("The session's dataset is not at %1 (nor beside the session file as it was saved). "
         "Locate its folder?")
          .arg(missing),
      QMessageBox::Open | QMessageBox::Cancel);
  if (answer != QMessageBox::Open) return {};
  return QFileDialog::getExistingDirectory(this, tr("Locate the dataset folder"));
}

}  // namespace ringcal::ui
