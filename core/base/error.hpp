// error.hpp: input errors as values. A message names the file, the key path and the problem;
// the command line maps an Error to exit code 2 (bad input) or 3 (no usable GL context).
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace core {

enum class ErrorKind { kBadInput = 2, kNoGl = 3 };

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

// A message as one line: newlines become spaces, trailing spaces go, and a JSON library's
// "[json.exception.parse_error.101] " id is dropped (tinygltf and nlohmann both emit them).
std::string one_line(std::string s);

inline Error bad_input(std::string message) {
  return Error{std::move(message), ErrorKind::kBadInput};
}

}  // namespace core
