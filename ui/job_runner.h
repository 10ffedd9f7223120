// Runs one long job at a time (detection, calibration) on a worker thread. Progress and the end
// come back to the GUI thread as queued signals carrying values; the job gets a cancel flag.
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>

#include "pipeline/session.h"

class QThread;

namespace ringcal::ui {

class JobRunner : public QObject {
  Q_OBJECT

 public:
  using Job = std::function<void(const std::atomic<bool>* cancel, const ProgressFn&)>;

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;  // cancels and waits for a running job

  // Starts `job` unless one is running (then returns false).
  bool Start(const QString& name, Job job);
  void Cancel();
  bool busy() const { return thread_ != nullptr; }
  // Blocks until the running job is over (for shutdown).
  void Wait();

 signals:
  void progress(const QString& stage, double fraction);
  void finished(const QString& name, bool cancelled);

 private:
  QThread* thread_ = nullptr;
  std::atomic<bool> cancel_{false};
};

}  // namespace ringcal::ui
