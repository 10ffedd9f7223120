// Runs one long job at a time (detection, calibration, report) on a worker thread. Progress comes
// back to the GUI thread as queued signals carrying values, the end as the job's own callback on
// the GUI thread; the job gets a cancel flag.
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
  // Called on the GUI thread once the job is over (busy() false by then).
  using Done = std::function<void(bool cancelled)>;

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;  // cancels and waits for a running job

  // Starts `job` unless one is running (then returns false); `done` follows its end.
  bool Start(Job job, Done done);
  void Cancel();
  bool busy() const { return thread_ != nullptr; }
  // Blocks until the running job is over (for shutdown).
  void Wait();

 signals:
  void progress(const QString& stage, double fraction);

 private:
  QThread* thread_ = nullptr;
  std::atomic<bool> cancel_{false};
};

}  // namespace ringcal::ui
