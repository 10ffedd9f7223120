#include "common/status.h"

#include "common/code_names.h"

namespace ringcal {

namespace {

constexpr CodeName<StatusCode> kNames[] = {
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
  return NameOfCode(kNames, code, "internal");
}

std::optional<StatusCode> StatusCodeFromName(const std::string& name) {
  return CodeOfName(kNames, name);
}

}  // namespace ringcal
