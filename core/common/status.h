// Status and StatusOr: how core reports bad user input.
//
// ringcal has three tiers of failure (docs/architecture.md):
//   1. bad user input (a missing file, a corrupt scan, a wrong key type): a Status whose message
//      names the file or pose and says what is wrong, in words the user understands;
//   2. broken preconditions inside core: an exception, caught at the job boundary;
//   3. internal invariants: assert.
// Readers in core/io never throw to their callers: they return a Status or a StatusOr<T>.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace ringcal {

class Status {
 public:
  Status() = default;  // ok
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return !message_.has_value(); }
  explicit operator bool() const { return ok(); }
  // The reason, empty when ok.
  const std::string& message() const {
    static const std::string kEmpty;
    return message_ ? *message_ : kEmpty;
  }

 private:
  explicit Status(std::string message) : message_(std::move(message)) {}
  std::optional<std::string> message_;
};

// Either a value or the Status that says why there is none.
template <typename T>
class StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}         // NOLINT: implicit on purpose
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT: implicit on purpose
    assert(!status_.ok() && "StatusOr built from an ok Status carries no value");
    if (status_.ok()) status_ = Status::Error("internal error: ok status without a value");
  }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return status_; }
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
