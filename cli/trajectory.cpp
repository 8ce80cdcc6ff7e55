#include "trajectory.hpp"

#include <string_view>
#include <tuple>
#include <vector>

#include "accel/number_text.hpp"
#include "accel/trajectory.hpp"
#include "number.hpp"

namespace accel::cli {
namespace {

constexpr std::string_view kHeader = "v,a_des";

struct Samples {
  std::vector<double> velocity;
  std::vector<double> a_des;
};

std::string read_all(std::FILE* in) {
  std::string text;
  char chunk[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, in)) > 0) text.append(chunk, got);
  return text;
}

InputError line_error(std::size_t line, std::string_view what, std::string_view got,
                      std::vector<std::string> keys = {}) {
  std::string message = "line ";
  message.append(std::to_string(line)).append(": ").append(what);
  message.append(", got '").append(got).append("'");
  return InputError{message, std::move(keys)};
}

bool blank(std::string_view text) {
  return text.find_first_not_of("\r\n") == std::string_view::npos;
}

Result<Samples> parse_samples(std::string_view text) {
  Samples samples;
  std::size_t line_number = 0;
  // Blank lines may end the file (an editor's last newline); elsewhere a
  // blank line is a missing sample.
  while (!text.empty() && !(line_number > 0 && blank(text))) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (++line_number == 1) {
      if (line != kHeader) return line_error(1, "expected the header v,a_des", line);
      continue;
    }
    const std::size_t comma = line.find(',');
    const std::string_view v_text = line.substr(0, comma);
    const std::string_view a_text =
        comma == std::string_view::npos ? std::string_view{} : line.substr(comma + 1);
    const auto v = number(v_text);
    const auto a_des = comma == std::string_view::npos ? std::nullopt : number(a_text);
    if (!v || !a_des) return line_error(line_number, "expected two numbers v,a_des", line);
    for (const auto& [value, name, field] :
         {std::tuple{*v, "v", v_text}, {*a_des, "a_des", a_text}}) {
      if (!value.underflows) continue;
      std::string message = "line " + std::to_string(line_number) + ": ";
      return InputError{message + underflow_message(name, field),
                        {name == std::string_view("v") ? "v" : "aDes"}};
    }
    samples.velocity.push_back(v->value);
    samples.a_des.push_back(a_des->value);
  }
  if (line_number == 0) return line_error(1, "expected the header v,a_des", "");
  return samples;
}

// False when the output could not be written.
bool write_bounds(std::FILE* out, const Samples& samples, const TrajectoryBounds& bounds) {
  std::string text(kHeader);
  text.append(",torque,a_min,a_max,worst_error\n");
  for (std::size_t i = 0; i < samples.velocity.size(); ++i) {
    for (const double value : {samples.velocity[i], samples.a_des[i], bounds.torque[i],
                               bounds.a_min[i], bounds.a_max[i], bounds.worst_error[i]}) {
      text.append(shortest_text(value)).push_back(',');
    }
    text.back() = '\n';
    if (text.size() > (1 << 20)) {
      if (std::fwrite(text.data(), 1, text.size(), out) != text.size()) return false;
      text.clear();
    }
  }
  return std::fwrite(text.data(), 1, text.size(), out) == text.size();
}

}  // namespace

Result<bool> run_trajectory(const ModelFamily& family, std::FILE* in, std::FILE* out) {
  const auto samples = parse_samples(read_all(in));
  if (!samples.ok()) return samples.input_error();
  const auto bounds = trajectory_bounds(family, samples.value().velocity, samples.value().a_des);
  if (!bounds.ok()) return bounds.input_error();
  return write_bounds(out, samples.value(), bounds.value());
}

}  // namespace accel::cli
