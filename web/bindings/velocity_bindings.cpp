// The band across velocity (velocity_sweep.hpp) for the JS API, plain or
// certified: the same parameters as the sweep over a_des, with v varied.
#include <emscripten/bind.h>

#include <optional>

#include "accel/velocity_sweep.hpp"
#include "conversions.hpp"

namespace accel::wasm {
namespace {

Result<VelocityBand> velocity_band_of(const GivenParameters& parameters, bool certified,
                                      const SweepRange& range,
                                      const std::optional<JointModel>& selected) {
  if (certified) {
    const auto set = interval_parameter_set(parameters, Request::given);
    if (!set.ok()) return set.input_error();
    return certified_velocity_band(set.value(), range, selected);
  }
  const auto resolved = resolve_case(parameter_set(parameters));
  if (!resolved.ok()) return resolved.input_error();
  return sweep_velocity_band(resolved.value().family, *resolved.value().command.a_des, range,
                             selected);
}

// The parameter block's case; range: [from, to, points] in v; model: [j, b, d], or undefined.
val velocity_sweep(const val& range, const val& model) {
  const auto [from, to, points] = doubles_of<3>(range);
  const auto count = sweep_points(points);
  if (!count.ok()) return failure(count);
  std::optional<JointModel> selected;
  if (!model.isUndefined()) {
    const auto [j, b, d] = doubles_of<3>(model);
    selected = JointModel{j, b, d};
  }
  const auto band = velocity_band_of(given_parameters(), certified_requested(),
                                     {from, to, count.value()}, selected);
  if (!band.ok()) return failure(band);
  val out = val::object();
  out.set("v", copy_out(band.value().v));
  out.set("lo", copy_out(band.value().a_min));
  out.set("hi", copy_out(band.value().a_max));
  out.set("nominal", copy_out(band.value().nominal));
  if (selected) out.set("selected", copy_out(band.value().selected));
  return out;
}

}  // namespace
}  // namespace accel::wasm

EMSCRIPTEN_BINDINGS(accel_velocity) {
  emscripten::function("velocitySweep", &accel::wasm::velocity_sweep);
}
