#include "batch.hpp"

#include "accel/parameters.hpp"
#include "json_line.hpp"
#include "report.hpp"

namespace accel::cli {
namespace {

Result<ParameterSet> parameters_of(const std::vector<JsonField>& fields) {
  ParameterSet parameters;
  for (const JsonField& field : fields) {
    const auto slot = parameter_field(field.key);
    if (!slot) return InputError{"unknown parameter " + field.key};
    if (parameters.*slot) return InputError{"duplicate parameter " + field.key};
    const double* value = std::get_if<double>(&field.value);
    if (!value) {
      const char* type = std::holds_alternative<bool>(field.value) ? "boolean" : "string";
      return InputError{field.key + " must be a number, got " + type};
    }
    parameters.*slot = *value;
  }
  return parameters;
}

}  // namespace

std::string batch_answer(std::string_view line) {
  const auto fields = parse_flat_object(line);
  if (!fields.ok()) return error_line(fields.error());
  const auto parameters = parameters_of(fields.value());
  if (!parameters.ok()) return error_line(parameters.error());
  const auto c = resolve_case(parameters.value());
  if (!c.ok()) return error_line(c.error());
  const auto bounds = acceleration_bounds(c.value().family, c.value().command);
  if (!bounds.ok()) return error_line(bounds.error());
  return batch_line(bounds.value());
}

void run_batch(std::FILE* in, std::FILE* out) {
  std::string line;
  std::string answers;
  char chunk[1 << 16];
  std::size_t got = 0;
  const auto answer = [&] {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    answers += batch_answer(line);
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
