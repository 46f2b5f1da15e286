// error.hpp: errors as values. A message names the file, the key path and the problem; the kind
// says whose fault it is. The command line maps kinds to exit codes (platforms/apps/cli).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace twinlight::core {

enum class ErrorKind {
  kBadInput,  // the user's input: a file, a flag, a value
  kNoGl,      // no usable GL context or driver (or a GL error inside a frame)
};

struct Error {
  std::string message;
  ErrorKind kind = ErrorKind::kBadInput;
};

// A value or an Error; the minimum of std::expected that C++20 lacks.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Success or an Error: what a function returns that has no value to give.
template <>
class Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};
using Status = Result<void>;

// A message as one line: newlines become spaces, other control bytes (a NUL) become \xNN,
// trailing spaces go, and a JSON library's
// "[json.exception.parse_error.101] " id is dropped (tinygltf and nlohmann both emit them).
std::string one_line(std::string s);

// A number for a message, as %g prints it: 1e+30, not thirty-one digits.
std::string format_number(double v);

inline Error bad_input(std::string message) {
  return Error{std::move(message), ErrorKind::kBadInput};
}

}  // namespace twinlight::core
