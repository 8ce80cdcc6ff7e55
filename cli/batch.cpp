#include "batch.hpp"

#include <poll.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "accel/beyond_box.hpp"
#include "accel/certified.hpp"
#include "accel/parameters.hpp"
#include "json_line.hpp"
#include "number.hpp"
#include "report.hpp"

namespace accel::cli {
namespace {

// Not a parameter: it chooses how the line's parameters are read.
constexpr std::string_view kCertified = "certified";

const char* type_name(const JsonScalar& value) {
  if (std::holds_alternative<JsonNumber>(value)) return "number";
  return std::holds_alternative<bool>(value) ? "boolean" : "string";
}

// "<key> must be <what>, got <the value's JSON type>".
InputError must_be(const JsonField& field, std::string_view what) {
  std::string message = field.key;
  message.append(" must be ").append(what).append(", got ").append(type_name(field.value));
  return InputError{message, {field.key}};
}

// The line's fields by parameter, in the order of beyond_box_names(), each
// given once. Unknown and repeated keys are refused first, in the order of
// the line, as the JS API refuses unknown keys before it reads a value.
struct LineFields {
  std::array<const JsonField*, kBeyondBoxNames> parameters{};
  const JsonField* certified = nullptr;
  // Whether a key beyond today's box is given: then the line is answered by
  // the beyond-box bound, else exactly as before.
  [[nodiscard]] bool beyond_box() const {
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      if (parameters[i] && beyond_box_names()[i].beyond_box) return true;
    }
    return false;
  }
};

Result<LineFields> fields_by_key(const std::vector<JsonField>& fields) {
  LineFields by_key;
  const auto& names = beyond_box_names();
  for (const JsonField& field : fields) {
    if (field.key == kCertified) {
      if (by_key.certified) return InputError{"duplicate key certified", {field.key}};
      by_key.certified = &field;
      continue;
    }
    std::size_t i = 0;
    while (i < names.size() && names[i].key != field.key) ++i;
    if (i == names.size()) return InputError{"unknown parameter " + field.key};
    if (by_key.parameters[i]) return InputError{"duplicate parameter " + field.key, {field.key}};
    by_key.parameters[i] = &field;
  }
  return by_key;
}

Result<bool> certified_of(const LineFields& fields, bool by_default) {
  if (!fields.certified) return by_default;
  const bool* value = std::get_if<bool>(&fields.certified->value);
  if (!value) return must_be(*fields.certified, "true or false");
  return *value;
}

// A JSON number as every text layer reads it (number.hpp).
Result<double> number_of(const JsonField& field, const JsonNumber& number) {
  if (number.underflows) return InputError{underflow_message(field.key, number.text), {field.key}};
  return number.value;
}

// Hands every parameter given to store(field, index) in key order, for both modes.
template <class Store>
std::optional<InputError> read_parameters(const LineFields& fields, Store store) {
  for (std::size_t i = 0; i < fields.parameters.size(); ++i) {
    if (!fields.parameters[i]) continue;
    if (auto error = store(*fields.parameters[i], i)) return error;
  }
  return std::nullopt;
}

Result<BeyondBoxParameters> parameters_of(const LineFields& fields) {
  BeyondBoxParameters parameters;
  const auto error = read_parameters(
      fields, [&](const JsonField& field, std::size_t i) -> std::optional<InputError> {
        const JsonNumber* number = std::get_if<JsonNumber>(&field.value);
        if (!number) return must_be(field, "a number");
        const auto value = number_of(field, *number);
        if (!value.ok()) return value.input_error();
        parameters.*beyond_box_names()[i].field = value.value();
        return std::nullopt;
      });
  if (error) return *error;
  return parameters;
}

// A number is that double exactly, a string the exact decimal it spells.
template <class Intervals>
Result<Intervals> interval_parameters_of(const LineFields& fields) {
  Intervals parameters;
  const auto error = read_parameters(
      fields, [&](const JsonField& field, std::size_t) -> std::optional<InputError> {
        if (const JsonNumber* number = std::get_if<JsonNumber>(&field.value)) {
          const auto value = number_of(field, *number);
          if (!value.ok()) return value.input_error();
          parameters.set(field.key, value.value());
          return std::nullopt;
        }
        if (const std::string* text = std::get_if<std::string>(&field.value)) {
          return parameters.set_decimal(field.key, *text);
        }
        return must_be(field, "a number or a decimal string");
      });
  if (error) return *error;
  return parameters;
}

std::string certified_answer(const LineFields& fields) {
  if (fields.beyond_box()) {
    const auto parameters = interval_parameters_of<IntervalBeyondBoxParameters>(fields);
    if (!parameters.ok()) return error_line(parameters.input_error());
    const auto bounds = certified_beyond_box_bounds(parameters.value());
    if (!bounds.ok()) return error_line(bounds.input_error());
    return json_line(bounds.value());
  }
  const auto parameters = interval_parameters_of<IntervalParameterSet>(fields);
  if (!parameters.ok()) return error_line(parameters.input_error());
  const auto bounds = certified_bounds(parameters.value());
  if (!bounds.ok()) return error_line(bounds.input_error());
  return batch_line(bounds.value());
}

// Whether more input can be read at once: answers are held while it can,
// so that a stream under load is written in large blocks, and sent as soon
// as it cannot, so that a program waiting for its answer gets it.
bool input_ready(int fd) {
  pollfd ready{fd, POLLIN, 0};
  return poll(&ready, 1, 0) > 0;
}

bool write_all(std::FILE* out, const std::string& text) {
  return std::fwrite(text.data(), 1, text.size(), out) == text.size() && std::fflush(out) == 0;
}

}  // namespace

std::string batch_answer(std::string_view line, bool certified) {
  const auto fields = parse_flat_object(line);
  if (!fields.ok()) return error_line(fields.input_error());
  const auto by_key = fields_by_key(fields.value());
  if (!by_key.ok()) return error_line(by_key.input_error());
  const auto certified_line = certified_of(by_key.value(), certified);
  if (!certified_line.ok()) return error_line(certified_line.input_error());
  if (certified_line.value()) return certified_answer(by_key.value());
  const auto parameters = parameters_of(by_key.value());
  if (!parameters.ok()) return error_line(parameters.input_error());
  if (by_key.value().beyond_box()) {
    const auto bounds = beyond_box_bounds(parameters.value());
    if (!bounds.ok()) return error_line(bounds.input_error());
    return json_line(bounds.value());
  }
  const auto c = resolve_case(parameters.value());
  if (!c.ok()) return error_line(c.input_error());
  const auto bounds = acceleration_bounds(c.value().family, c.value().command);
  if (!bounds.ok()) return error_line(bounds.input_error());
  return batch_line(bounds.value());
}

bool run_batch(std::FILE* in, std::FILE* out, bool certified) {
  constexpr std::size_t kHeld = 1 << 20;
  const int fd = fileno(in);
  std::string line;
  std::string answers;
  char chunk[1 << 16];
  while (true) {
    const ssize_t got = read(fd, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    std::string_view rest(chunk, static_cast<std::size_t>(got));
    for (std::size_t end; (end = rest.find('\n')) != std::string_view::npos;) {
      line.append(rest.substr(0, end));
      rest.remove_prefix(end + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      answers += batch_answer(line, certified);
      answers += '\n';
      line.clear();
    }
    line.append(rest);
    if (answers.size() > kHeld || (!answers.empty() && !input_ready(fd))) {
      if (!write_all(out, answers)) return false;
      answers.clear();
    }
  }
  if (!line.empty()) {
    if (line.back() == '\r') line.pop_back();
    answers += batch_answer(line, certified);
    answers += '\n';
  }
  return write_all(out, answers);
}

}  // namespace accel::cli
