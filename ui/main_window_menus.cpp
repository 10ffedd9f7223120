// The workbench's menus, toolbar and shortcuts, and the small actions behind them.
#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QShortcut>
#include <QTableView>
#include <QToolBar>
#include <QUndoStack>

#include "export_dialog.h"
#include "main_window.h"
#include "pose_table_model.h"

namespace ringcal::ui {

void MainWindow::BuildMenus(const std::vector<QDockWidget*>& docks) {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open dataset..."), this, &MainWindow::OpenDatasetDialog);
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open the &sample data"), this, &MainWindow::OpenSample);
  file->addAction(tr("Open s&ession..."), this, &MainWindow::OpenSessionDialog);
  QAction* save = file->addAction(tr("&Save session..."), this, [this] {
    QString path = session_path_;
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, tr("Save the session"), "calibration.ringcal",
                                          tr("ringcal sessions (*.ringcal)"));
    if (!path.isEmpty()) SaveSession(path);
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save dataset &manifest"), this, &MainWindow::SaveManifestDialog);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Undo and redo as QUndoStack's own actions behave (enabled when possible, the command's text
  // in the label), and each says in the log what it undid or redid.
  auto step_action = [this](const QString& verb, const QString& done, bool forward) {
    auto* a = new QAction(verb, this);
    a->setObjectName(forward ? "redoAction" : "undoAction");
    a->setEnabled(forward ? undo_->canRedo() : undo_->canUndo());
    connect(undo_, forward ? &QUndoStack::canRedoChanged : &QUndoStack::canUndoChanged, a,
            &QAction::setEnabled);
    connect(
        undo_, forward ? &QUndoStack::redoTextChanged : &QUndoStack::undoTextChanged, a,
        [a, verb](const QString& text) { a->setText(text.isEmpty() ? verb : verb + " " + text); });
    connect(a, &QAction::triggered, this, [this, done, forward] {
      const QString text = forward ? undo_->redoText() : undo_->undoText();
      if (forward ? !undo_->canRedo() : !undo_->canUndo()) return;
      forward ? undo_->redo() : undo_->undo();
      Log(done.arg(text));
    });
    return a;
  };
  QAction* undo = step_action(tr("&Undo"), tr("undone: %1"), false);
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = step_action(tr("&Redo"), tr("redone: %1"), true);
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  QMenu* calib = menuBar()->addMenu(tr("&Calibration"));
  calibrate_action_ = calib->addAction(tr("&Calibrate"), this, &MainWindow::Calibrate);
  calibrate_action_->setShortcut(QKeySequence(tr("Ctrl+R")));
  QAction* export_action = calib->addAction(tr("&Export..."), this, [this] { OpenExportDialog(); });
  export_action->setShortcut(QKeySequence(tr("Ctrl+E")));
  calib->addAction(tr("Save &report..."), this, &MainWindow::SaveReportDialog);
  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), pose_view_);
  space->setContext(Qt::WidgetShortcut);
  connect(space, &QShortcut::activated, this, &MainWindow::ToggleSelectedPose);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : docks) view->addAction(d->toggleViewAction());
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  bar->addAction(open);
  bar->addAction(calibrate_action_);
}

void MainWindow::ToggleSelectedPose() {
  const int row = CurrentPose();
  if (row < 0) return;
  const QModelIndex use = pose_model_->index(row, PoseTableModel::kUse);
  const bool used = use.data(Qt::CheckStateRole).toInt() == Qt::Checked;
  pose_model_->setData(use, used ? Qt::Unchecked : Qt::Checked, Qt::CheckStateRole);
}

ExportDialog* MainWindow::OpenExportDialog() {
  if (!last_solve_.result) {
    ReportError(tr("Nothing to export"), tr("Calibrate first (Ctrl+R)."));
    return nullptr;
  }
  auto* dialog = new ExportDialog(*last_solve_.result, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();
  return dialog;
}

}  // namespace ringcal::ui
