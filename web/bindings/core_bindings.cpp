// The functions the WebAssembly module exports. web/api/index.mjs calls them
// with what web/api/read-arguments.mjs read from the caller's arguments
// (numbers, Float64Arrays, decimal strings), and conversions.hpp turns those
// into the core's types and the core's answers into JS values. Every rule and
// message about the model is the core's.
//
// Nothing here throws: a failure comes back as a value (conversions.hpp's
// failure()), which the JS side turns into an AccelInputError. A C++
// exception would reach JS as a bare number.
#include <emscripten/bind.h>
#include <malloc.h>

#include <cmath>
#include <optional>
#include <string>

#include "accel/decimal_text.hpp"
#include "accel/number_text.hpp"
#include "conversions.hpp"

namespace accel::wasm {
namespace {

// The core's keys, in the order of the parameters' numbers and texts.
val parameter_keys() {
  val keys = val::array();
  for (std::size_t i = 0; i < parameter_names().size(); ++i) {
    keys.set(i, std::string(parameter_names()[i].key));
  }
  return keys;
}

val bounds(const val& numbers, unsigned given, const val& texts, bool certified) {
  const GivenParameters parameters{numbers, given, texts};
  if (certified) {
    const auto set = interval_parameter_set(parameters, Request::given);
    if (!set.ok()) return failure(set);
    const auto result = certified_bounds(set.value());
    return result.ok() ? bounds_object(result.value()) : failure(result);
  }
  const auto resolved = resolve_case(parameter_set(parameters));
  if (!resolved.ok()) return failure(resolved);
  const auto& [family, command] = resolved.value();
  const auto result = acceleration_bounds(family, command);
  return result.ok() ? bounds_object(result.value(), family) : failure(result);
}

// The sweep varies the request itself, so aDes and torque are ignored (once
// read as numbers, or in certified mode as decimals).
Result<Band> band_of(const GivenParameters& parameters, bool certified, const SweepRange& range,
                     const std::optional<JointModel>& selected) {
  if (certified) {
    const auto set = interval_parameter_set(parameters, Request::varied);
    if (!set.ok()) return set.input_error();
    return certified_sweep_band(set.value(), range, selected);
  }
  // A zero torque stands in for the request so that the core still checks the box and v.
  ParameterSet state = parameter_set(parameters);
  state.a_des.reset();
  state.torque = 0;
  const auto resolved = resolve_case(state);
  if (!resolved.ok()) return resolved.input_error();
  return sweep_band(resolved.value().family, resolved.value().command.velocity, range, selected);
}

// range: [from, to, points]; model: [j, b, d], or undefined for no selected model.
val sweep(const val& numbers, unsigned given, const val& texts, bool certified, const val& range,
          const val& model) {
  const auto [from, to, points] = doubles_of<3>(range);
  const auto count = sweep_points(points);
  if (!count.ok()) return failure(count);
  std::optional<JointModel> selected;
  if (!model.isUndefined()) {
    const auto [j, b, d] = doubles_of<3>(model);
    selected = JointModel{j, b, d};
  }
  const auto band =
      band_of({numbers, given, texts}, certified, {from, to, count.value()}, selected);
  return band.ok() ? band_object(band.value(), selected.has_value()) : failure(band);
}

// model: [j, b, d].
val actual(const val& numbers, unsigned given, const val& model) {
  const auto resolved = resolve_case(parameter_set({numbers, given, val::undefined()}));
  if (!resolved.ok()) return failure(resolved);
  const auto [j, b, d] = doubles_of<3>(model);
  const auto response =
      model_response(resolved.value().family, resolved.value().command, JointModel{j, b, d});
  return response.ok() ? response_object(response.value()) : failure(response);
}

// position: [sJ, sB, sD].
val selected_model(const val& numbers, unsigned given, const val& position) {
  const auto family = resolve_family(parameter_set({numbers, given, val::undefined()}));
  if (!family.ok()) return failure(family);
  const auto [s_j, s_b, s_d] = doubles_of<3>(position);
  const auto model = model_at(family.value(), {s_j, s_b, s_d});
  return model.ok() ? model_object(model.value()) : failure(model);
}

// The samples give v and aDes, so those of the parameters are ignored, as in sweep.
val trajectory(const val& numbers, unsigned given, const val& v, const val& a_des) {
  const auto family = resolve_family(parameter_set({numbers, given, val::undefined()}));
  if (!family.ok()) return failure(family);
  const auto bounds = trajectory_bounds(family.value(), doubles_of(v), doubles_of(a_des));
  return bounds.ok() ? trajectory_object(bounds.value()) : failure(bounds);
}

// The check keeps the int conversion defined and the text short.
std::optional<InputError> check_decimals(double decimals) {
  if (std::trunc(decimals) == decimals && decimals >= 0 && decimals <= 30) return std::nullopt;
  return InputError{"decimals must be an integer from 0 to 30, got " + shortest_text(decimals),
                    {"decimals"}};
}

// A certified end as the page prints it: rounded outward, so that the printed
// interval still contains the truth.
template <std::string (*Format)(double, int, Notation)>
val formatted(double value, double decimals) {
  if (auto broken = check_decimals(decimals)) return failure(*broken);
  return val(Format(value, static_cast<int>(decimals), Notation::fixed));
}

// A certified value [lo, hi] as a readout (format_enclosure).
val format_enclosure_of(double lo, double hi, double decimals) {
  if (!(lo <= hi)) {
    return failure(InputError{"enclosure must be [lo, hi] with lo <= hi, got [" +
                                  shortest_text(lo) + ", " + shortest_text(hi) + "]",
                              {"enclosure"}});
  }
  if (auto broken = check_decimals(decimals)) return failure(*broken);
  return enclosure_object(format_enclosure({lo, hi}, static_cast<int>(decimals)));
}

// Bytes malloc has handed out and not taken back, so that tests can see a leak
// of any size; the heap size alone only changes once the free space runs out.
double malloc_in_use() { return mallinfo().uordblks; }

}  // namespace
}  // namespace accel::wasm

EMSCRIPTEN_BINDINGS(accel_core) {
  using namespace accel::wasm;
  emscripten::function("parameterKeys", &parameter_keys);
  emscripten::function("bounds", &bounds);
  emscripten::function("sweep", &sweep);
  emscripten::function("actual", &actual);
  emscripten::function("selectedModel", &selected_model);
  emscripten::function("trajectory", &trajectory);
  emscripten::function("formatDown", &formatted<accel::format_down>);
  emscripten::function("formatUp", &formatted<accel::format_up>);
  emscripten::function("formatEnclosure", &format_enclosure_of);
  emscripten::function("mallocInUse", &malloc_in_use);
}
