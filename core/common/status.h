// Status and StatusOr: how core reports bad user input.
//
// ringcal has three tiers of failure (docs/architecture.md):
//   1. bad user input (a missing file, a corrupt scan, a wrong key type): a Status whose message
//      names the file or pose and says what is wrong, in words the user understands, and whose
//      code says the kind of fault, for scripts and tests to compare;
//   2. broken preconditions inside core: an exception, caught at the job boundary;
//   3. internal invariants: assert.
// Readers in core/io never throw to their callers: they return a Status or a StatusOr<T>.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace ringcal {

// The kind of a bad input. The names (StatusCodeName) are printed by the CLI beside the message:
// a contract, never changing meaning. A new code goes into the names table (status.cpp) too, and
// before kInternal, which stays the last: tests walk the codes up to it.
enum class StatusCode {
  kOk,
  kNotFound,        // a file, folder, pose, camera or required key that is not there
  kNotAFile,        // there, but not the kind of entry needed: a folder for a file (or the
                    // reverse), a device, a pipe
  kUnreadable,      // the system refuses to look at it or read it (permissions, a link loop,
                    // an I/O error)
  kTooLarge,        // beyond a limit ringcal states: bytes, pixels, values, nesting, counts
  kMalformed,       // cannot be parsed: syntax, truncated, corrupt, of another format
  kBadValue,        // parsed, but a value is of the wrong type, out of range or not allowed
  kUnsupported,     // a format, version, encoding or model this ringcal does not read
  kInconsistent,    // each part valid, but they disagree: sizes, duplicates, pairs
  kWouldOverwrite,  // an output that would replace an input, a folder's other files, or another
                    // output of the same run
  kWriteFailed,     // an output that could not be written (nothing damaged is left)
  kTooFew,          // fewer than a job needs: images showing the pattern, poses, views
  kNotDetermined,   // enough data, but they do not determine the estimate (degenerate, diverged)
  kCancelled,       // the user stopped the work
  kInternal,        // ringcal's or a library's own failure (a Status built wrongly, a trial that
                    // threw, libpng unable to start), never the user's: the CLI exits 1
};

// The code's name: "not_found".
const char* StatusCodeName(StatusCode code);
// The code of a name; none for an unknown one.
std::optional<StatusCode> StatusCodeFromName(const std::string& name);

class Status {
 public:
  Status() = default;  // ok
  static Status Ok() { return Status(); }
  // Every error says its kind and its words together.
  static Status Error(StatusCode code, std::string message) {
    assert(code != StatusCode::kOk && "an error needs a code other than kOk");
    return Status(code == StatusCode::kOk ? StatusCode::kInternal : code, std::move(message));
  }

  bool ok() const { return !message_.has_value(); }
  explicit operator bool() const { return ok(); }
  StatusCode code() const { return code_; }
  // The reason, empty when ok.
  const std::string& message() const {
    static const std::string kEmpty;
    return message_ ? *message_ : kEmpty;
  }
  // The same fault with its context before the words ("--set: " + message); ok stays ok.
  Status Prefixed(const std::string& context) const {
    return ok() ? *this : Status(code_, context + *message_);
  }

 private:
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  StatusCode code_ = StatusCode::kOk;
  std::optional<std::string> message_;
};

// Either a value or the Status that says why there is none.
template <typename T>
class StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}         // NOLINT: implicit on purpose
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT: implicit on purpose
    assert(!status_.ok() && "StatusOr built from an ok Status carries no value");
    if (status_.ok())
      status_ = Status::Error(StatusCode::kInternal, "internal error: ok status without a value");
  }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return status_; }
  StatusCode code() const { return status_.code(); }
  const std::string& message() const { return status_.message(); }

  const T& value() const& {
    assert(ok());
    return *value_;
  }
  T& value() & {
    assert(ok());
    return *value_;
  }
  T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace ringcal
