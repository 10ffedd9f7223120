// The engine's log reaches its listeners, from the session's worker threads too, and stops when
// a listener is removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <vector>

#include "common/log.h"
#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

struct Collected {
  std::mutex m;
  std::vector<std::pair<LogLevel, std::string>> lines;
  bool Has(LogLevel level, const std::string& text) {
    std::lock_guard<std::mutex> lock(m);
    return std::any_of(lines.begin(), lines.end(),
                       [&](const auto& l) { return l.first == level && l.second == text; });
  }
};

TEST(Log, ListenersGetEveryMessageUntilRemoved) {
  Collected c;
  const int id = AddLogListener([&](LogLevel level, const std::string& text) {
    std::lock_guard<std::mutex> lock(c.m);
    c.lines.emplace_back(level, text);
  });
  LogWarning("a warning");
  LogError("an error");
  EXPECT_TRUE(c.Has(LogLevel::kWarning, "a warning"));
  EXPECT_TRUE(c.Has(LogLevel::kError, "an error"));
  RemoveLogListener(id);
  LogInfo("not heard");
  EXPECT_FALSE(c.Has(LogLevel::kInfo, "not heard"));
}

TEST(Log, TheSessionLogsEachPoseAndTheSolve) {
  Collected c;
  const int id = AddLogListener([&](LogLevel level, const std::string& text) {
    std::lock_guard<std::mutex> lock(c.m);
    c.lines.emplace_back(level, text);
  });
  std::vector<std::string> warnings;
  auto session =
      pipeline::Session::Open(test::DataDir() / "../../resources/sample", {}, {}, &warnings);
  ASSERT_TRUE(session.ok()) << session.message();
  ASSERT_TRUE(session->Detect());
  ASSERT_TRUE(session->Solve().result.has_value());
  RemoveLogListener(id);
  for (const char* pose : {"p01", "p04", "p08"})
    EXPECT_TRUE(c.Has(LogLevel::kInfo, std::string("pose '") + pose + "': ok")) << pose;
  std::lock_guard<std::mutex> lock(c.m);
  EXPECT_TRUE(std::any_of(c.lines.begin(), c.lines.end(), [](const auto& l) {
    return l.second.rfind("solved from 8 of 8 poses: residual ", 0) == 0;
  }));
}

}  // namespace
}  // namespace ringcal
