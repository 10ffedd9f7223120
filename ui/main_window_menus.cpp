// The workbench's menus, toolbar and shortcuts, and the small actions behind them.
#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QShortcut>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QUndoStack>
#include <algorithm>

#include "common/version.h"
#include "export_dialog.h"
#include "job_runner.h"
#include "main_window.h"
#include "picture_view.h"
#include "pose_table_model.h"
#include "residual_chart.h"
#include "start_page.h"

namespace ringcal::ui {

void MainWindow::BuildMenus(const std::vector<QDockWidget*>& docks) {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open dataset..."), this, &MainWindow::OpenDatasetDialog);
  open->setShortcut(QKeySequence::Open);
  QMenu* recent = file->addMenu(tr("Open &recent"));
  recent->setObjectName("recentMenu");
  connect(recent, &QMenu::aboutToShow, this, [this, recent] { FillRecentMenu(recent); });
  FillRecentMenu(recent);
  file->addAction(tr("Open the &sample data"), this, &MainWindow::OpenSample);
  QAction* open_session =
      file->addAction(tr("Open s&ession..."), this, &MainWindow::OpenSessionDialog);
  open_session->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
  QAction* save = file->addAction(tr("&Save session..."), this, [this] {
    QString path = session_path_;
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, tr("Save the session"), "calibration.ringcal",
                                          tr("ringcal sessions (*.ringcal)"));
    if (!path.isEmpty()) SaveSession(path);
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save dataset &manifest"), this, &MainWindow::SaveManifestDialog);
  QAction* close = file->addAction(tr("&Close"), this, &MainWindow::CloseDataset);
  close->setShortcut(QKeySequence::Close);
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
  export_action_ = calib->addAction(tr("&Export..."), this, [this] { OpenExportDialog(); });
  export_action_->setObjectName("exportAction");
  export_action_->setShortcut(QKeySequence(tr("Ctrl+E")));
  report_action_ = calib->addAction(tr("Save &report..."), this, &MainWindow::SaveReportDialog);
  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), pose_view_);
  space->setContext(Qt::WidgetShortcut);
  connect(space, &QShortcut::activated, this, &MainWindow::ToggleSelectedPose);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  // From anywhere in the window, not only inside the table.
  QAction* next = view->addAction(tr("&Next pose"), this, [this] { StepPose(+1); });
  next->setObjectName("nextPoseAction");
  next->setShortcuts({QKeySequence(tr("Alt+Down")), QKeySequence(Qt::Key_F8)});
  QAction* previous = view->addAction(tr("&Previous pose"), this, [this] { StepPose(-1); });
  previous->setObjectName("previousPoseAction");
  previous->setShortcuts({QKeySequence(tr("Alt+Up")), QKeySequence(tr("Shift+F8"))});
  for (QAction* a : {next, previous}) a->setShortcutContext(Qt::WindowShortcut);
  view->addSeparator();
  for (QDockWidget* d : docks) view->addAction(d->toggleViewAction());
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&How to calibrate"), this, &MainWindow::ShowHowTo)
      ->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&About ringcal"), this, [this] {
    QMessageBox::about(
        this, tr("About ringcal"),
        tr("<b>%1</b><p>The rigid transform between a lidar and a camera from a few poses of a "
           "target board: the ring of Rodriguez, Fr&eacute;mont and Bonnifait (2008), a "
           "chessboard or a hole board; with how far to trust it.</p><p>The command line "
           "<tt>ringcal</tt> runs the same engine.</p>")
            .arg(QString::fromUtf8(kSoftware)));
  });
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

void MainWindow::FillRecentMenu(QMenu* menu) {
  menu->clear();
  const QStringList paths = RecentPaths();
  for (const QString& path : paths) {
    QAction* a = menu->addAction(path, this, [this, path] { OpenPath(path); });
    a->setToolTip(path.endsWith(".ringcal") ? tr("a session") : tr("a dataset"));
  }
  if (paths.isEmpty()) menu->addAction(tr("(nothing opened yet)"))->setEnabled(false);
}

void MainWindow::StepPose(int step) {
  const int rows = pose_view_->model() ? pose_view_->model()->rowCount() : 0;
  if (rows == 0) return;
  // In the order shown (the table may be sorted), wrapping neither way.
  const int shown = pose_view_->currentIndex().isValid() ? pose_view_->currentIndex().row() : -1;
  const int to = std::clamp(shown + step, 0, rows - 1);
  pose_view_->selectRow(to);
}

void MainWindow::CloseDataset() {
  if (!session_ && showing_start_page()) return;
  if (!ConfirmDiscard()) return;
  if (jobs_->busy()) {
    // As Quit does: unsaved work asked about, the job cancelled; the worker still holds the
    // session, so the dataset closes once the job has stopped (OnJobEnded).
    close_when_job_ends_ = true;
    jobs_->Cancel();
    statusBar()->showMessage(tr("Closing once the running job has stopped…"));
    return;
  }
  session_.reset();
  last_solve_ = {};
  calibrated_once_ = false;
  session_path_.clear();
  pose_model_->SetDataset(Dataset{});
  thumbnails_.clear();
  results_->clear();
  ShowWarnings({});
  chart_->SetBars({});
  image_tab_->SetPicture({});
  image_tab_->SetCaption({});
  overlay_tab_->SetPicture({});
  undo_->clear();
  SetDirty(false);
  SetTitle({});
  start_page_->Refresh();
  pages_->setCurrentWidget(start_page_);
  statusBar()->showMessage(tr("No dataset open"));
  Guide();
  UpdateActions();
}

void MainWindow::ShowHowTo() {
  auto* box = new QMessageBox(QMessageBox::NoIcon, tr("How to calibrate"),
                              tr("<ol>"
                                 "<li><b>Open</b> a dataset (Ctrl+O): a folder with "
                                 "<tt>dataset.yaml</tt>, or images and scans paired by name. "
                                 "Each pose is detected: a thumbnail, and ok or why not for the "
                                 "camera and the lidar.</li>"
                                 "<li><b>Look</b> at each pose (Alt+Up / Alt+Down from anywhere): "
                                 "the detections over the image, the points in the 3D lidar tab. "
                                 "Untick (Space) a pose that looks wrong; draw a region where two "
                                 "targets are in view.</li>"
                                 "<li><b>Calibrate</b> (Ctrl+R). Poses that disagree with the "
                                 "rest are left out and say why; the summary gives the 1-sigma of "
                                 "the transform and each pose's leave-one-out shift.</li>"
                                 "<li><b>Check</b> the lidar drawn over the images (Overlay tab); "
                                 "add poses where the warnings ask for them.</li>"
                                 "<li><b>Export</b> (Ctrl+E) for ROS, OpenCV, KITTI, Autoware or "
                                 "URDF, and save the session (Ctrl+S).</li></ol>"),
                              QMessageBox::Close, this);
  box->setObjectName("howTo");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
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
