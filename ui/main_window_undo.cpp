// The workbench's curation history: reject/accept and parameter edits as undoable commands, and
// what applying one does (re-solve from the cached detections, or detect again first).
#include <QUndoCommand>
#include <QUndoStack>

#include "job_runner.h"
#include "main_window.h"
#include "parameters_panel.h"
#include "pipeline/parameters.h"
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
  edits_.Push(
      UseKey(pose),
      [pose, use](pipeline::Session* s) {
        if (s->rejected().count(pose) == (use ? 0u : 1u)) return EditEffect::kNone;
        if (use)
          s->Accept(pose);
        else
          s->Reject(pose);
        return EditEffect::kSolve;
      },
      use);
  SetDirty(true);
  Log(use ? tr("pose '%1' accepted").arg(id) : tr("pose '%1' rejected").arg(id));
  ApplyEdits();  // now, or when the running job ends
}

// What the edit takes again is told when it is applied (ApplyOptions), not by the panel's flag.
void MainWindow::OnParametersEdited(const pipeline::SessionOptions& before,
                                    const pipeline::SessionOptions& after, bool) {
  undo_->push(new ValueCommand<pipeline::SessionOptions>(
      tr("change the parameters"), before, after,
      [this](const pipeline::SessionOptions& o) { ApplyOptions(o); }));
}

void MainWindow::ApplyOptions(const pipeline::SessionOptions& options) {
  parameters_->SetOptions(options);
  if (!session_) return;
  SetDirty(true);
  // A solver parameter re-solves (once the user has calibrated); a detection one detects every
  // pose again; the options are the whole set, so the one queued last holds the edits before it.
  // Which, the registry tells against what the panel showed: the session's options with the
  // camera model it took.
  edits_.Push(kOptionsKey, [this, options](pipeline::Session* s) {
    pipeline::SessionOptions shown = s->options();
    shown.camera_model = s->camera_model();
    const auto effect = pipeline::EffectOfChange(shown, options);
    if (!effect) return EditEffect::kNone;
    if (*effect == pipeline::ParameterEffect::kSolve) {
      s->SetSolveOptions(options);
      Log(tr("solver parameters changed"));
      return EditEffect::kSolve;
    }
    s->SetOptions(options);
    shown = options;  // the model the session could take
    shown.camera_model = s->camera_model();
    parameters_->SetOptions(shown);
    Log(tr("detection parameters changed: detecting every pose again"));
    return EditEffect::kDetect;
  });
  ApplyEdits();  // now, or when the running job ends
}

}  // namespace ringcal::ui
