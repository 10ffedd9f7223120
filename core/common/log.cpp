#include "common/log.h"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <map>
#include <memory>
#include <mutex>

namespace ringcal {

namespace {

// Hands each message to the listeners; base_sink's mutex serialises the calls.
class ListenerSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  int Add(LogListener l) {
    std::lock_guard<std::mutex> lock(mutex_);
    listeners_[next_] = std::move(l);
    return next_++;
  }
  void Remove(int id) {
    std::lock_guard<std::mutex> lock(mutex_);
    listeners_.erase(id);
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    const LogLevel level = msg.level >= spdlog::level::err    ? LogLevel::kError
                           : msg.level >= spdlog::level::warn ? LogLevel::kWarning
                                                              : LogLevel::kInfo;
    const std::string text(msg.payload.begin(), msg.payload.end());
    for (auto& [id, l] : listeners_) l(level, text);
  }
  void flush_() override {}

 private:
  std::map<int, LogListener> listeners_;
  int next_ = 0;
};

struct Log {
  std::shared_ptr<ListenerSink> sink = std::make_shared<ListenerSink>();
  std::shared_ptr<spdlog::logger> logger = std::make_shared<spdlog::logger>("ringcal", sink);
  Log() { logger->set_level(spdlog::level::info); }
};

Log& TheLog() {
  static Log log;
  return log;
}

}  // namespace

void LogInfo(const std::string& message) {
  TheLog().logger->info(message);
}
void LogWarning(const std::string& message) {
  TheLog().logger->warn(message);
}
void LogError(const std::string& message) {
  TheLog().logger->error(message);
}

int AddLogListener(LogListener listener) {
  return TheLog().sink->Add(std::move(listener));
}
void RemoveLogListener(int id) {
  TheLog().sink->Remove(id);
}

}  // namespace ringcal
