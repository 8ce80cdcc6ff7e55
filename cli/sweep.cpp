#include "sweep.hpp"

#include "accel/number_text.hpp"
#include "accel/parameters.hpp"
#include "accel/velocity_sweep.hpp"

namespace accel::cli {
namespace {

std::string csv(const char* swept, const std::vector<double>& x, const std::vector<double>& lo,
                const std::vector<double>& hi) {
  std::string out = std::string(swept) + ",a_min,a_max\n";
  for (std::size_t i = 0; i < x.size(); ++i) {
    out.append(shortest_text(x[i])).append(",").append(shortest_text(lo[i]));
    out.append(",").append(shortest_text(hi[i])).append("\n");
  }
  return out;
}

}  // namespace

Result<SweepAxis> sweep_axis(const std::string& name) {
  if (name == "aDes") return SweepAxis::a_des;
  if (name == "v") return SweepAxis::v;
  return InputError{"--sweep expects aDes or v, got '" + name + "'"};
}

Result<std::string> sweep_csv(const ParameterSet& parameters, SweepAxis axis,
                              const SweepRange& range) {
  const auto resolved = resolve_case(parameters);
  if (!resolved.ok()) return resolved.input_error();
  const auto& [family, command] = resolved.value();
  if (axis == SweepAxis::v) {
    const auto band = sweep_velocity_band(family, *command.a_des, range);
    if (!band.ok()) return band.input_error();
    return csv("v", band.value().v, band.value().a_min, band.value().a_max);
  }
  const auto band = sweep_band(family, command.velocity, range);
  if (!band.ok()) return band.input_error();
  return csv("a_des", band.value().a_des, band.value().a_min, band.value().a_max);
}

Result<std::string> certified_sweep_csv(IntervalParameterSet parameters, SweepAxis axis,
                                        const SweepRange& range) {
  if (axis == SweepAxis::v) {
    const auto band = certified_velocity_band(parameters, range);
    if (!band.ok()) return band.input_error();
    return csv("v", band.value().v, band.value().a_min, band.value().a_max);
  }
  const auto band = certified_sweep_band(parameters, range);
  if (!band.ok()) return band.input_error();
  return csv("a_des", band.value().a_des, band.value().a_min, band.value().a_max);
}

}  // namespace accel::cli
