// Calibration > Save report: the HTML report of the last result, drawn and written on the worker.
#include <QFileDialog>

#include "common/files.h"
#include "job_runner.h"
#include "main_window.h"
#include "pipeline/report_html.h"
#include "pipeline/summary_text.h"

namespace ringcal::ui {

bool MainWindow::SaveReport(const QString& path) {
  if (!session_ || !last_solve_.result || jobs_->busy()) return false;
  const pipeline::Session* s = session_.get();
  const pipeline::Session::SolveOutcome* solve = &last_solve_;
  report_path_ = path;
  report_error_.clear();
  QString* error = &report_error_;
  const std::string file = path.toStdString();
  const bool started = jobs_->Start(
      [s, solve, error, file](const std::atomic<bool>*, const ProgressFn& p) {
        const Status written = WriteFileAtomically(
            file,
            pipeline::CalibrationReportHtml(
                *s, *solve->result, pipeline::FormatSummary(solve->summary, *solve->result), p));
        if (!written.ok()) *error = QString::fromStdString(written.message());
      },
      [this](bool cancelled) { OnJobEnded(&MainWindow::OnReportEnded, cancelled); });
  UpdateActions();
  return started;
}

void MainWindow::SaveReportDialog() {
  if (!last_solve_.result) {
    ReportError(tr("No report yet"), tr("Calibrate first (Ctrl+R)."));
    return;
  }
  QString path =
      QFileDialog::getSaveFileName(this, tr("Save the calibration report"),
                                   "calibration_report.html", tr("HTML pages (*.html *.htm)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(".html", Qt::CaseInsensitive) && !path.endsWith(".htm", Qt::CaseInsensitive))
    path += ".html";
  if (!SaveReport(path))
    ReportError(tr("Busy"), tr("Wait for the running job to end, or cancel it, first."));
}

bool MainWindow::OnReportEnded(bool) {
  if (report_error_.isEmpty())
    Log(tr("report written to %1").arg(report_path_));
  else
    ReportError(tr("The report could not be written"), report_error_);
  emit reportFinished(report_error_.isEmpty());
  return true;
}

}  // namespace ringcal::ui
