// The workbench's curation history: reject/accept and parameter edits as undoable commands, and
// what applying one does (re-solve from the cached detections, or detect again first).
#include <QUndoCommand>
#include <QUndoStack>

#include "job_runner.h"
#include "main_window.h"
#include "parameters_panel.h"
#include "pose_table_model.h"
#include "value_command.h"

namespace ringcal::ui {

namespace {

// A pose's use box, ticked or unticked. The tick itself did the first application.
class UseCommand : public QUndoCommand {
 public:
  UseCommand(MainWindow* w, const QString& id, bool use)
      : QUndoCommand(use ? QObject::tr("accept pose %1").arg(id)
                         : QObject::tr("reject pose %1").arg(id)),
        w_(w),
        id_(id),
        use_(use) {}
  void redo() override {
    if (first_) {
      first_ = false;
      return;
    }
    w_->ApplyUse(id_, use_);
  }
  void undo() override { w_->ApplyUse(id_, !use_); }

 private:
  MainWindow* w_;
  QString id_;
  bool use_, first_ = true;
};

}  // namespace

void MainWindow::OnUseToggled(const QString& id, bool use) {
  if (!session_) return;
  undo_->push(new UseCommand(this, id, use));
  QueueUse(id, use);
}

void MainWindow::ApplyUse(const QString& id, bool use) {
  if (!session_) return;
  pose_model_->SetRejected(id.toStdString(), !use);
  QueueUse(id, use);
}

void MainWindow::QueueUse(const QString& id, bool use) {
  const std::string pose = id.toStdString();
  // Re-solved from the cached detections once the user has calibrated.
  edits_.Push("use/" + pose, EditEffect::kSolve, [pose, use](pipeline::Session* s, EditEffect) {
    if (use)
      s->Accept(pose);
    else
      s->Reject(pose);
  });
  SetDirty(true);
  Log(use ? tr("pose '%1' accepted").arg(id) : tr("pose '%1' rejected").arg(id));
  ApplyEdits();  // now, or when the running job ends
}

void MainWindow::OnParametersEdited(const pipeline::SessionOptions& before,
                                    const pipeline::SessionOptions& after, bool detection) {
  undo_->push(new ValueCommand<pipeline::SessionOptions>(
      tr("change the parameters"), before, after,
      [this, detection](const pipeline::SessionOptions& o) { ApplyOptions(o, detection); }));
}

void MainWindow::ApplyOptions(const pipeline::SessionOptions& options, bool detection) {
  parameters_->SetOptions(options);
  if (!session_) return;
  SetDirty(true);
  // A solver parameter re-solves (once the user has calibrated); a detection one detects every
  // pose again. The options are the whole set, so the one queued last holds the edits before it.
  edits_.Push("options", detection ? EditEffect::kDetect : EditEffect::kSolve,
              [this, options](pipeline::Session* s, EditEffect effect) {
                if (effect != EditEffect::kDetect) {
                  s->SetSolverOptions(options.solver);
                  Log(tr("solver parameters changed"));
                  return;
                }
                s->SetOptions(options);
                pipeline::SessionOptions shown = options;  // the model the session could take
                shown.camera_model = s->camera_model();
                parameters_->SetOptions(shown);
                Log(tr("detection parameters changed: detecting every pose again"));
              });
  ApplyEdits();  // now, or when the running job ends
}

}  // namespace ringcal::ui
