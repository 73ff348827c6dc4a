// Errors as values. Result<T> is shaped like std::expected<T, Error> (GCC 12 has no <expected>).
// User input never throws: every stage that can fail on data returns a Result.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace choros {

// A sentence the user can act on, optionally located in a file (1-based line and column; 0 =
// unknown).
struct Error {
  std::string message;
  std::string file;
  int line = 0;
  int column = 0;

  // "FILE:LINE:COL: message", dropping the parts that are unknown.
  [[nodiscard]] std::string Format() const;
};

Error MakeError(std::string message);
Error MakeFileError(std::string file, int line, int column, std::string message);

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value)
      : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  [[nodiscard]] bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// Result of an operation that produces nothing but can fail.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT: implicit by design
  static Status Ok() { return {}; }

  [[nodiscard]] bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    assert(failed_);
    return error_;
  }

 private:
  Error error_;
  bool failed_ = false;
};

}  // namespace choros
