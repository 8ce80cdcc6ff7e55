// A value or the message saying which input rule was broken.
//
// The core reports invalid input as a value rather than an exception so that
// every caller (the CLI, the WebAssembly binding, tests) handles it the same
// way and no exception ever has to cross the WebAssembly boundary.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace accel {

struct InputError {
  std::string message;
};

template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}           // NOLINT: implicit by design
  Result(InputError error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
  [[nodiscard]] const T& value() const { return std::get<T>(state_); }
  [[nodiscard]] const std::string& error() const { return std::get<InputError>(state_).message; }

 private:
  std::variant<T, InputError> state_;
};

}  // namespace accel
