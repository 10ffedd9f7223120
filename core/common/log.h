// The engine's log: what it did and what it saw (each pose's verdict, the intrinsics estimate,
// the solve), for whoever listens. spdlog carries it (thread-safe: the session logs from its
// workers); nothing is printed unless a listener is added, so the CLI's output stays its own.
#pragma once

#include <functional>
#include <string>

namespace ringcal {

enum class LogLevel { kInfo, kWarning, kError };

void LogInfo(const std::string& message);
void LogWarning(const std::string& message);
void LogError(const std::string& message);

// Called for every message from then on, on the thread that logged it. Returns an id for
// RemoveLogListener.
using LogListener = std::function<void(LogLevel, const std::string&)>;
int AddLogListener(LogListener listener);
void RemoveLogListener(int id);

}  // namespace ringcal
