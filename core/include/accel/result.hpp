// A value or the input rule that was broken: its message and the keys of
// the parameters it concerns.
//
// The core reports invalid input as a value rather than an exception so that
// every caller (the CLI, the WebAssembly binding, tests) handles it the same
// way and no exception ever has to cross the WebAssembly boundary.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace accel {

// How a message spells its symbols: ascii as the CLI and the JS API do
// ("J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0"), lesson as the lesson and
// the page do ("J_min = Ĵ − r_J = 1 − 1.2 = −0.2 must be > 0").
enum class Symbols { ascii, lesson };

// marked: the message with each symbol, operator and sign marked, so that
// text() spells it in either notation from one table (messages.cpp); text
// without marks reads the same in both.
// keys: the API keys (jHat, rJ, aDes, ...; j, b, d of a model; from, to,
// points of a sweep) of the inputs the broken rule concerns, in the order
// the message names them, so that a front end can place the message by them
// rather than by its wording. Empty for a rule about no input in particular.
struct InputError {
  std::string marked;
  std::vector<std::string> keys = {};

  [[nodiscard]] std::string text(Symbols symbols = Symbols::ascii) const;
};

template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}           // NOLINT: implicit by design
  Result(InputError error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
  [[nodiscard]] const T& value() const { return std::get<T>(state_); }
  [[nodiscard]] const InputError& input_error() const { return std::get<InputError>(state_); }
  [[nodiscard]] std::string error() const { return input_error().text(); }

 private:
  std::variant<T, InputError> state_;
};

}  // namespace accel
