#include "common/status.h"

namespace ringcal {

namespace {

struct Named {
  StatusCode code;
  const char* name;
};

constexpr Named kNames[] = {
    {StatusCode::kOk, "ok"},
    {StatusCode::kNotFound, "not_found"},
    {StatusCode::kNotAFile, "not_a_file"},
    {StatusCode::kUnreadable, "unreadable"},
    {StatusCode::kTooLarge, "too_large"},
    {StatusCode::kMalformed, "malformed"},
    {StatusCode::kBadValue, "bad_value"},
    {StatusCode::kUnsupported, "unsupported"},
    {StatusCode::kInconsistent, "inconsistent"},
    {StatusCode::kWouldOverwrite, "would_overwrite"},
    {StatusCode::kWriteFailed, "write_failed"},
    {StatusCode::kTooFew, "too_few"},
    {StatusCode::kNotDetermined, "not_determined"},
    {StatusCode::kCancelled, "cancelled"},
    {StatusCode::kInternal, "internal"},
};

}  // namespace

const char* StatusCodeName(StatusCode code) {
  for (const Named& n : kNames)
    if (n.code == code) return n.name;
  return "internal";
}

std::optional<StatusCode> StatusCodeFromName(const std::string& name) {
  for (const Named& n : kNames)
    if (name == n.name) return n.code;
  return std::nullopt;
}

}  // namespace ringcal
