#include "batch.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "accel/certified.hpp"
#include "accel/parameters.hpp"
#include "json_line.hpp"
#include "report.hpp"

namespace accel::cli {
namespace {

// Not a parameter: it chooses how the line's parameters are read.
constexpr std::string_view kCertified = "certified";

const char* type_name(const JsonScalar& value) {
  if (std::holds_alternative<double>(value)) return "number";
  return std::holds_alternative<bool>(value) ? "boolean" : "string";
}

// "<key> must be <what>, got <the value's JSON type>".
InputError must_be(const JsonField& field, std::string_view what) {
  std::string message = field.key;
  message.append(" must be ").append(what).append(", got ").append(type_name(field.value));
  return InputError{message};
}

Result<bool> certified_of(const std::vector<JsonField>& fields, bool by_default) {
  std::optional<bool> certified;
  for (const JsonField& field : fields) {
    if (field.key != kCertified) continue;
    if (certified) return InputError{"duplicate key certified"};
    const bool* value = std::get_if<bool>(&field.value);
    if (!value) return must_be(field, "true or false");
    certified = *value;
  }
  return certified.value_or(by_default);
}

// Hands every parameter field to store(field, slot) once, in both modes
// alike; `read` is the set being filled, to catch a repeated key.
template <class Store>
std::optional<InputError> read_parameters(const std::vector<JsonField>& fields,
                                          const ParameterSet& read, Store store) {
  for (const JsonField& field : fields) {
    const auto slot = parameter_field(field.key);
    if (!slot) {
      if (field.key == kCertified) continue;
      return InputError{"unknown parameter " + field.key};
    }
    if (read.*slot) return InputError{"duplicate parameter " + field.key};
    if (auto error = store(field, slot)) return error;
  }
  return std::nullopt;
}

Result<ParameterSet> parameters_of(const std::vector<JsonField>& fields) {
  ParameterSet parameters;
  const auto error = read_parameters(
      fields, parameters, [&](const JsonField& field, auto slot) -> std::optional<InputError> {
        const double* value = std::get_if<double>(&field.value);
        if (!value) return must_be(field, "a number");
        parameters.*slot = *value;
        return std::nullopt;
      });
  if (error) return *error;
  return parameters;
}

// A number is that double exactly, a string the exact decimal it spells.
Result<IntervalParameterSet> interval_parameters_of(const std::vector<JsonField>& fields) {
  IntervalParameterSet parameters;
  const auto error = read_parameters(
      fields, parameters.lower(), [&](const JsonField& field, auto) -> std::optional<InputError> {
        if (const double* value = std::get_if<double>(&field.value)) {
          parameters.set(field.key, *value);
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

std::string certified_answer(const std::vector<JsonField>& fields) {
  const auto parameters = interval_parameters_of(fields);
  if (!parameters.ok()) return error_line(parameters.error());
  const auto bounds = certified_bounds(parameters.value());
  if (!bounds.ok()) return error_line(bounds.error());
  return batch_line(bounds.value());
}

}  // namespace

std::string batch_answer(std::string_view line, bool certified) {
  const auto fields = parse_flat_object(line);
  if (!fields.ok()) return error_line(fields.error());
  const auto certified_line = certified_of(fields.value(), certified);
  if (!certified_line.ok()) return error_line(certified_line.error());
  if (certified_line.value()) return certified_answer(fields.value());
  const auto parameters = parameters_of(fields.value());
  if (!parameters.ok()) return error_line(parameters.error());
  const auto c = resolve_case(parameters.value());
  if (!c.ok()) return error_line(c.error());
  const auto bounds = acceleration_bounds(c.value().family, c.value().command);
  if (!bounds.ok()) return error_line(bounds.error());
  return batch_line(bounds.value());
}

void run_batch(std::FILE* in, std::FILE* out, bool certified) {
  std::string line;
  std::string answers;
  char chunk[1 << 16];
  std::size_t got = 0;
  const auto answer = [&] {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    answers += batch_answer(line, certified);
    answers += '\n';
    line.clear();
    if (answers.size() > (1 << 20)) {
      std::fwrite(answers.data(), 1, answers.size(), out);
      answers.clear();
    }
  };
  while ((got = std::fread(chunk, 1, sizeof chunk, in)) > 0) {
    for (std::size_t i = 0; i < got; ++i) {
      if (chunk[i] == '\n') {
        answer();
      } else {
        line += chunk[i];
      }
    }
  }
  if (!line.empty()) answer();
  std::fwrite(answers.data(), 1, answers.size(), out);
  std::fflush(out);
}

}  // namespace accel::cli
