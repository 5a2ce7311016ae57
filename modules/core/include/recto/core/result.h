#pragma once
/// Result<T>: a value, or an Error caused by the data (a corrupt file, a missing side)
/// that a user can act on. Bugs (broken preconditions) throw through RECTO_CHECK instead.
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "recto/core/check.h"

namespace recto {

/// What kind of failure the data caused; commands map BadInput/NotFound/Conflict/Locked/
/// Corrupt to exit status 2 and Io/Internal to 1.
enum class ErrorCode {
  BadInput,   ///< the input is malformed or not what the operation accepts
  NotFound,   ///< a named file, folio, side or book does not exist
  Conflict,   ///< the change clashes with what exists (duplicate label, ...)
  Locked,     ///< another process holds the book
  Corrupt,    ///< stored data fails verification (hash mismatch, integrity check)
  Io,         ///< the operating system refused (disk full, permissions)
  Cancelled,  ///< the user or a job stopped the work
  Internal,   ///< an unexpected failure inside Recto
};

/// Short English name of an error code, for logs and JSON ("bad_input", ...).
const char* errorCodeName(ErrorCode code);

/// One failure: a code and a message a user can act on.
struct Error {
  ErrorCode code = ErrorCode::Internal;
  std::string message;
};

/// Result of an operation that returns nothing on success.
class Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design
  static Status ok() { return {}; }
  [[nodiscard]] bool isOk() const { return !error_.has_value(); }
  explicit operator bool() const { return isOk(); }
  /// The error; precondition: !isOk().
  [[nodiscard]] const Error& error() const {
    RECTO_CHECK(error_.has_value(), "Status::error() on success");
    return *error_;
  }

 private:
  std::optional<Error> error_;
};

/// A value of type T or an Error.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design
  [[nodiscard]] bool isOk() const { return state_.index() == 0; }
  explicit operator bool() const { return isOk(); }
  [[nodiscard]] const T& value() const& {
    RECTO_CHECK(isOk(), "Result::value() on error: " + std::get<1>(state_).message);
    return std::get<0>(state_);
  }
  [[nodiscard]] T& value() & {
    RECTO_CHECK(isOk(), "Result::value() on error: " + std::get<1>(state_).message);
    return std::get<0>(state_);
  }
  [[nodiscard]] T&& value() && {
    RECTO_CHECK(isOk(), "Result::value() on error: " + std::get<1>(state_).message);
    return std::get<0>(std::move(state_));
  }
  [[nodiscard]] const Error& error() const {
    RECTO_CHECK(!isOk(), "Result::error() on success");
    return std::get<1>(state_);
  }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const T& operator*() const& { return value(); }
  /// The error as a Status, to pass a failure up.
  [[nodiscard]] Status status() const { return isOk() ? Status() : Status(error()); }

 private:
  std::variant<T, Error> state_;
};

}  // namespace recto
