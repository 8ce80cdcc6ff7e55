// The Embind layer: reads JS objects into the core's types and writes the
// core's results back as JS objects. Every rule and every message about the
// model is the core's; this file only checks that each value is a number under
// a known key (and that sweep points fit the core's int, and that trajectory
// samples are arrays of numbers).
//
// Nothing here throws. A failure comes back as its message, a string, which
// web/api/index.mjs turns into an AccelInputError: a C++ exception would reach
// JS as a bare number, and a JS exception unwinding through the wasm frames
// would skip their destructors.
#include <emscripten/bind.h>
#include <emscripten/val.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/number_text.hpp"
#include "accel/parameters.hpp"
#include "accel/trajectory.hpp"

namespace accel::wasm {
namespace {

using emscripten::val;

template <typename T>
InputError error_of(const Result<T>& result) {
  return InputError{result.error()};
}

std::string type_name(const val& value) {
  return value.isNull() ? "null" : value.typeOf().as<std::string>();
}

// Reading a key of undefined or null would throw in JS, through the wasm frames.
std::optional<InputError> check_object(const val& object, const std::string& name) {
  if (type_name(object) == "object") return std::nullopt;
  return InputError{name + " must be an object, got " + type_name(object)};
}

// A misspelt key would otherwise be ignored, its value silently missing.
template <typename Known>
std::optional<InputError> check_keys(const val& object, const std::string& unknown, Known known) {
  static const val object_class = val::global("Object");
  const val keys = object_class.call<val>("keys", object);
  const int count = keys["length"].as<int>();
  for (int i = 0; i < count; ++i) {
    const auto key = keys[i].as<std::string>();
    if (!known(key)) return InputError{unknown + " " + key};
  }
  return std::nullopt;
}

// The number under key, or nothing when the key is absent or undefined.
Result<std::optional<double>> number_at(const val& object, const val& key,
                                        const std::string& label) {
  const val value = object[key];
  if (value.isUndefined()) return std::optional<double>{};
  if (!value.isNumber()) return InputError{label + " must be a number, got " + type_name(value)};
  return std::optional<double>{value.as<double>()};
}

// The keys are the core's parameter_names(); which of them a case needs is
// the core's rule, so absent keys stay absent here.
Result<ParameterSet> parameters_from(const val& object) {
  // The keys as JS strings, made once: making them on every call cost a quarter of it.
  static const std::vector<val> keys = [] {
    std::vector<val> keys;
    for (const auto& name : parameter_names()) keys.emplace_back(std::string(name.key));
    return keys;
  }();
  if (auto broken = check_object(object, "parameters")) return *broken;
  const auto known = [](const std::string& key) { return parameter_field(key) != nullptr; };
  if (auto broken = check_keys(object, "unknown parameter", known)) return *broken;
  ParameterSet parameters;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const ParameterName& name = parameter_names()[i];
    const auto number = number_at(object, keys[i], std::string(name.key));
    if (!number.ok()) return error_of(number);
    parameters.*name.field = number.value();
  }
  return parameters;
}

Result<Case> case_from(const val& object) {
  const auto parameters = parameters_from(object);
  if (!parameters.ok()) return error_of(parameters);
  return resolve_case(parameters.value());
}

// The numbers of an argument such as the model {j, b, d}: every key required,
// no other key allowed but also_allowed.
template <std::size_t N>
Result<std::array<double, N>> numbers_from(const val& object, const std::string& name,
                                           const std::array<std::string_view, N>& keys,
                                           std::string_view also_allowed = {}) {
  if (auto broken = check_object(object, name)) return *broken;
  const auto known = [&](const std::string& key) {
    return key == also_allowed || std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  if (auto broken = check_keys(object, "unknown " + name + " key", known)) return *broken;
  std::array<double, N> numbers{};
  for (std::size_t i = 0; i < N; ++i) {
    const std::string key(keys[i]);
    const auto number = number_at(object, val(key), name + " " + key);
    if (!number.ok()) return error_of(number);
    if (!number.value()) return InputError{"missing " + name + " key " + key};
    numbers[i] = *number.value();
  }
  return numbers;
}

Result<JointModel> model_from(const val& object) {
  const auto numbers = numbers_from<3>(object, "model", {"j", "b", "d"});
  if (!numbers.ok()) return error_of(numbers);
  const auto [j, b, d] = numbers.value();
  return JointModel{j, b, d};
}

val pair(Interval range) {
  val pair = val::array();
  pair.set(0, range.lo);
  pair.set(1, range.hi);
  return pair;
}

const char* end_name(End end) { return end == End::min ? "min" : "max"; }

// A copy: a view into the heap would go stale when the memory grows.
val copy_out(const std::vector<double>& values) {
  return val(emscripten::typed_memory_view(values.size(), values.data())).call<val>("slice");
}

val bounds(const val& parameters) {
  const auto resolved = case_from(parameters);
  if (!resolved.ok()) return val(resolved.error());
  const auto& [family, command] = resolved.value();
  const auto result = acceleration_bounds(family, command);
  if (!result.ok()) return val(result.error());
  const AccelerationBounds& bounds = result.value();

  val candidates = val::array();
  for (std::size_t i = 0; i < bounds.candidates.size(); ++i) {
    const Candidate& c = bounds.candidates[i];
    val candidate = val::object();
    candidate.set("numerator", end_name(c.numerator));
    candidate.set("inertia", end_name(c.inertia));
    candidate.set("acceleration", c.acceleration);
    candidate.set("attainsMin", c.attains_min);
    candidate.set("attainsMax", c.attains_max);
    candidates.set(i, candidate);
  }
  val box = val::object();
  box.set("inertia", pair(family.inertia));
  box.set("damping", pair(family.damping));
  box.set("disturbance", pair(family.disturbance));

  val out = val::object();
  out.set("torque", bounds.torque);
  out.set("numerator", pair(bounds.numerator));
  out.set("acceleration", pair(bounds.acceleration));
  if (bounds.worst_error) out.set("worstError", *bounds.worst_error);
  out.set("candidates", candidates);
  out.set("box", box);
  return out;
}

val sweep(const val& parameters, const val& range) {
  const auto given = parameters_from(parameters);
  if (!given.ok()) return val(given.error());
  // The sweep varies the request itself, so aDes and torque (numbers, as
  // checked) are ignored; a zero torque stands in for them so that the core
  // still checks the box and v.
  ParameterSet state = given.value();
  state.a_des.reset();
  state.torque = 0;
  const auto resolved = resolve_case(state);
  if (!resolved.ok()) return val(resolved.error());

  const auto numbers = numbers_from<3>(range, "sweep", {"from", "to", "points"}, "model");
  if (!numbers.ok()) return val(numbers.error());
  const auto [from, to, points] = numbers.value();
  // SweepRange holds an int, and converting any other double to int is undefined.
  if (!(std::trunc(points) == points && std::abs(points) <= INT_MAX)) {
    return val("sweep points must be an integer, got " + shortest_text(points));
  }
  std::optional<JointModel> selected;
  if (const val model = range["model"]; !model.isUndefined()) {
    const auto read = model_from(model);
    if (!read.ok()) return val(read.error());
    selected = read.value();
  }
  const auto band = sweep_band(resolved.value().family, resolved.value().command.velocity,
                               {from, to, static_cast<int>(points)}, selected);
  if (!band.ok()) return val(band.error());

  val out = val::object();
  out.set("aDes", copy_out(band.value().a_des));
  out.set("lo", copy_out(band.value().a_min));
  out.set("hi", copy_out(band.value().a_max));
  out.set("nominal", copy_out(band.value().nominal));
  if (selected) out.set("selected", copy_out(band.value().selected));
  return out;
}

val actual(const val& parameters, const val& model) {
  const auto resolved = case_from(parameters);
  if (!resolved.ok()) return val(resolved.error());
  const auto joint = model_from(model);
  if (!joint.ok()) return val(joint.error());
  const auto response =
      model_response(resolved.value().family, resolved.value().command, joint.value());
  if (!response.ok()) return val(response.error());
  const ModelResponse& r = response.value();

  val inside = val::object();
  inside.set("inertia", r.inside_box.inertia);
  inside.set("damping", r.inside_box.damping);
  inside.set("disturbance", r.inside_box.disturbance);
  val out = val::object();
  out.set("acceleration", r.acceleration);
  if (r.error) out.set("error", *r.error);
  out.set("insideBox", r.inside_box.all());
  out.set("inside", inside);
  return out;
}

val selected_model(const val& parameters, const val& position) {
  const auto set = parameters_from(parameters);
  if (!set.ok()) return val(set.error());
  const auto family = resolve_family(set.value());
  if (!family.ok()) return val(family.error());
  const auto numbers = numbers_from<3>(position, "position", {"sJ", "sB", "sD"});
  if (!numbers.ok()) return val(numbers.error());
  const auto [s_j, s_b, s_d] = numbers.value();
  const auto model = model_at(family.value(), {s_j, s_b, s_d});
  if (!model.ok()) return val(model.error());

  val out = val::object();
  out.set("j", model.value().inertia);
  out.set("b", model.value().damping);
  out.set("d", model.value().disturbance);
  return out;
}

// The samples of a Float64Array, or an array of numbers, copied into the heap
// at once by TypedArray.set rather than one val access a sample.
Result<std::vector<double>> samples_from(const val& samples, const std::string& name) {
  static const val float64_array = val::global("Float64Array");
  static const val array = val::global("Array");
  if (!samples.instanceof (float64_array)) {
    if (!array.call<bool>("isArray", samples)) {
      return InputError{name + " must be a Float64Array or an array of numbers, got " +
                        type_name(samples)};
    }
    const int count = samples["length"].as<int>();
    for (int i = 0; i < count; ++i) {
      if (!samples[i].isNumber()) {
        return InputError{name + "[" + std::to_string(i) + "] must be a number, got " +
                          type_name(samples[i])};
      }
    }
  }
  std::vector<double> values(samples["length"].as<std::size_t>());
  val(emscripten::typed_memory_view(values.size(), values.data())).call<void>("set", samples);
  return values;
}

val trajectory(const val& parameters, const val& samples) {
  const auto given = parameters_from(parameters);
  if (!given.ok()) return val(given.error());
  // The samples give v and aDes, so those of the parameters are ignored, as in sweep.
  const auto family = resolve_family(given.value());
  if (!family.ok()) return val(family.error());
  if (auto broken = check_object(samples, "samples")) return val(broken->message);
  const auto known = [](const std::string& key) { return key == "v" || key == "aDes"; };
  if (auto broken = check_keys(samples, "unknown samples key", known)) return val(broken->message);
  for (const char* key : {"v", "aDes"}) {
    if (samples[key].isUndefined()) return val(std::string("missing samples key ") + key);
  }
  const auto v = samples_from(samples["v"], "samples v");
  if (!v.ok()) return val(v.error());
  const auto a_des = samples_from(samples["aDes"], "samples aDes");
  if (!a_des.ok()) return val(a_des.error());
  const auto bounds = trajectory_bounds(family.value(), v.value(), a_des.value());
  if (!bounds.ok()) return val(bounds.error());

  val out = val::object();
  out.set("torque", copy_out(bounds.value().torque));
  out.set("lo", copy_out(bounds.value().a_min));
  out.set("hi", copy_out(bounds.value().a_max));
  out.set("worstError", copy_out(bounds.value().worst_error));
  return out;
}

// Bytes malloc has handed out and not taken back, so that tests can see a leak
// of any size; the heap size alone only changes once the free space runs out.
double malloc_in_use() { return mallinfo().uordblks; }

}  // namespace
}  // namespace accel::wasm

EMSCRIPTEN_BINDINGS(accel_core) {
  emscripten::function("bounds", &accel::wasm::bounds);
  emscripten::function("sweep", &accel::wasm::sweep);
  emscripten::function("actual", &accel::wasm::actual);
  emscripten::function("selectedModel", &accel::wasm::selected_model);
  emscripten::function("trajectory", &accel::wasm::trajectory);
  emscripten::function("mallocInUse", &accel::wasm::malloc_in_use);
}
