#include "job_runner.h"

#include <QThread>

namespace ringcal::ui {

JobRunner::JobRunner(QObject* parent) : QObject(parent) {}

JobRunner::~JobRunner() {
  Cancel();
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
}

bool JobRunner::Start(Job job, Done done) {
  if (thread_) return false;
  cancel_ = false;
  thread_ = QThread::create([this, job = std::move(job)] {
    const ProgressFn report = [this](const std::string& stage, double fraction) {
      const QString text = QString::fromStdString(stage);
      QMetaObject::invokeMethod(
          this, [this, text, fraction] { emit progress(text, fraction); }, Qt::QueuedConnection);
    };
    job(&cancel_, report);
  });
  connect(thread_, &QThread::finished, this, [this, done = std::move(done)] {
    thread_->deleteLater();
    thread_ = nullptr;
    if (done) done(cancel_.load());
  });
  thread_->start();
  return true;
}

void JobRunner::Cancel() {
  cancel_ = true;
}

void JobRunner::Wait() {
  if (thread_) thread_->wait();
}

}  // namespace ringcal::ui
