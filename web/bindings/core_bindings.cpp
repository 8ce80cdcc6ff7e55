// The Embind layer: reads JS objects into the core's types and writes the
// core's results back as JS objects. Every rule and every message about the
// model is the core's; this file only checks that each value is a number under
// a known key, or in certified mode a number or a string (and that sweep
// points fit the core's int, and that trajectory samples are arrays of numbers).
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
#include "accel/certified.hpp"
#include "accel/decimal_text.hpp"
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

// The keys as JS strings, made once: making them on every call cost a quarter of it.
const std::vector<val>& parameter_keys() {
  static const std::vector<val> keys = [] {
    std::vector<val> keys;
    for (const auto& name : parameter_names()) keys.emplace_back(std::string(name.key));
    return keys;
  }();
  return keys;
}

// bounds and sweep also take the switch certified among the parameters.
enum class Switch { none, certified };

std::optional<InputError> check_parameters(const val& object, Switch allowed) {
  if (auto broken = check_object(object, "parameters")) return broken;
  const auto known = [allowed](const std::string& key) {
    return parameter_field(key) != nullptr || (allowed == Switch::certified && key == "certified");
  };
  return check_keys(object, "unknown parameter", known);
}

// The keys are the core's parameter_names(); which of them a case needs is
// the core's rule, so absent keys stay absent here.
Result<ParameterSet> parameters_from(const val& object, Switch allowed = Switch::none) {
  if (auto broken = check_parameters(object, allowed)) return *broken;
  ParameterSet parameters;
  for (std::size_t i = 0; i < parameter_keys().size(); ++i) {
    const ParameterName& name = parameter_names()[i];
    const auto number = number_at(object, parameter_keys()[i], std::string(name.key));
    if (!number.ok()) return error_of(number);
    parameters.*name.field = number.value();
  }
  return parameters;
}

Result<bool> certified_from(const val& parameters) {
  const val flag = parameters["certified"];
  if (flag.isUndefined()) return false;
  if (type_name(flag) != "boolean") {
    return InputError{"certified must be true or false, got " + type_name(flag)};
  }
  return flag.as<bool>();
}

// In certified mode a number is that double exactly and a string is the
// decimal it spells (decimal_text.hpp). The request keys are checked but left
// out where the caller varies the request itself, as the sweep does.
enum class Request { given, varied };

Result<IntervalParameterSet> interval_parameters_from(const val& object, Request request) {
  IntervalParameterSet parameters;
  IntervalParameterSet left_out;
  for (std::size_t i = 0; i < parameter_keys().size(); ++i) {
    const std::string_view key = parameter_names()[i].key;
    const val value = object[parameter_keys()[i]];
    if (value.isUndefined()) continue;
    const bool varied = request == Request::varied && (key == "aDes" || key == "torque");
    IntervalParameterSet& into = varied ? left_out : parameters;
    if (value.isNumber()) {
      into.set(key, value.as<double>());
    } else if (value.isString()) {
      if (auto broken = into.set_decimal(key, value.as<std::string>())) return *broken;
    } else {
      std::string message(key);
      message += " must be a number or a decimal string, got ";
      return InputError{message += type_name(value)};
    }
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

val candidate_of(End numerator, End inertia, const val& acceleration, bool attains_min,
                 bool attains_max) {
  val candidate = val::object();
  candidate.set("numerator", end_name(numerator));
  candidate.set("inertia", end_name(inertia));
  candidate.set("acceleration", acceleration);
  candidate.set("attainsMin", attains_min);
  candidate.set("attainsMax", attains_max);
  return candidate;
}

val box_of(Interval inertia, Interval damping, Interval disturbance) {
  val box = val::object();
  box.set("inertia", pair(inertia));
  box.set("damping", pair(damping));
  box.set("disturbance", pair(disturbance));
  return box;
}

val ends_pair(const EnclosedEnds& ends) {
  val both = val::array();
  both.set(0, pair(ends.min));
  both.set(1, pair(ends.max));
  return both;
}

// Each end of each certified range enclosed on its own: [[lo, hi], [lo, hi]].
val ends_of(const CertifiedBounds& bounds) {
  val ends = val::object();
  ends.set("numerator", ends_pair(bounds.numerator_ends));
  ends.set("acceleration", ends_pair(bounds.acceleration_ends));
  ends.set("inertia", ends_pair(bounds.box.inertia_ends));
  ends.set("damping", ends_pair(bounds.box.damping_ends));
  ends.set("disturbance", ends_pair(bounds.box.disturbance_ends));
  if (bounds.worst_error_enclosure) ends.set("worstError", pair(*bounds.worst_error_enclosure));
  return ends;
}

val certified_bounds_of(const val& parameters) {
  const auto given = interval_parameters_from(parameters, Request::given);
  if (!given.ok()) return val(given.error());
  const auto result = certified_bounds(given.value());
  if (!result.ok()) return val(result.error());
  const CertifiedBounds& bounds = result.value();

  val candidates = val::array();
  for (std::size_t i = 0; i < bounds.candidates.size(); ++i) {
    const CertifiedCandidate& c = bounds.candidates[i];
    candidates.set(i, candidate_of(c.numerator, c.inertia, pair(c.acceleration), c.attains_min,
                                   c.attains_max));
  }
  val out = val::object();
  out.set("torque", pair(bounds.torque));
  out.set("numerator", pair(bounds.numerator));
  out.set("acceleration", pair(bounds.acceleration));
  if (bounds.worst_error) out.set("worstError", *bounds.worst_error);
  out.set("candidates", candidates);
  out.set("tightest", bounds.tightest);
  out.set("box", box_of(bounds.box.inertia, bounds.box.damping, bounds.box.disturbance));
  out.set("ends", ends_of(bounds));
  return out;
}

val bounds(const val& parameters) {
  if (auto broken = check_parameters(parameters, Switch::certified)) return val(broken->message);
  const auto certified = certified_from(parameters);
  if (!certified.ok()) return val(certified.error());
  if (certified.value()) return certified_bounds_of(parameters);

  const auto given = parameters_from(parameters, Switch::certified);
  if (!given.ok()) return val(given.error());
  const auto resolved = resolve_case(given.value());
  if (!resolved.ok()) return val(resolved.error());
  const auto& [family, command] = resolved.value();
  const auto result = acceleration_bounds(family, command);
  if (!result.ok()) return val(result.error());
  const AccelerationBounds& bounds = result.value();

  val candidates = val::array();
  for (std::size_t i = 0; i < bounds.candidates.size(); ++i) {
    const Candidate& c = bounds.candidates[i];
    candidates.set(
        i, candidate_of(c.numerator, c.inertia, val(c.acceleration), c.attains_min, c.attains_max));
  }
  val out = val::object();
  out.set("torque", bounds.torque);
  out.set("numerator", pair(bounds.numerator));
  out.set("acceleration", pair(bounds.acceleration));
  if (bounds.worst_error) out.set("worstError", *bounds.worst_error);
  out.set("candidates", candidates);
  out.set("box", box_of(family.inertia, family.damping, family.disturbance));
  return out;
}

// The sweep varies the request itself, so aDes and torque are ignored (once
// checked to be numbers, or in certified mode decimals).
Result<Band> band_of(const val& parameters, const SweepRange& range,
                     const std::optional<JointModel>& selected) {
  const auto certified = certified_from(parameters);
  if (!certified.ok()) return error_of(certified);
  if (certified.value()) {
    const auto given = interval_parameters_from(parameters, Request::varied);
    if (!given.ok()) return error_of(given);
    return certified_sweep_band(given.value(), range, selected);
  }
  const auto given = parameters_from(parameters, Switch::certified);
  if (!given.ok()) return error_of(given);
  // A zero torque stands in for the request so that the core still checks the box and v.
  ParameterSet state = given.value();
  state.a_des.reset();
  state.torque = 0;
  const auto resolved = resolve_case(state);
  if (!resolved.ok()) return error_of(resolved);
  return sweep_band(resolved.value().family, resolved.value().command.velocity, range, selected);
}

val sweep(const val& parameters, const val& range) {
  if (auto broken = check_parameters(parameters, Switch::certified)) return val(broken->message);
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
  const auto band = band_of(parameters, {from, to, static_cast<int>(points)}, selected);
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

// The checks keep the int conversion defined and the text short.
Result<int> decimals_from(const val& decimals) {
  const double k = decimals.isNumber() ? decimals.as<double>() : -1;
  if (!(std::trunc(k) == k && k >= 0 && k <= 30)) {
    return InputError{"decimals must be an integer from 0 to 30, got " +
                      (decimals.isNumber() ? shortest_text(k) : type_name(decimals))};
  }
  return static_cast<int>(k);
}

// A certified end as the page prints it: rounded outward, so that the printed
// interval still contains the truth. The text comes wrapped, a bare string
// being a failure here.
template <std::string (*Format)(double, int, Notation)>
val formatted(const val& value, const val& decimals) {
  if (!value.isNumber()) return val("value must be a number, got " + type_name(value));
  const auto k = decimals_from(decimals);
  if (!k.ok()) return val(k.error());
  val out = val::object();
  out.set("text", Format(value.as<double>(), k.value(), Notation::fixed));
  return out;
}

// A certified value as a readout: { digits (or null), lo, hi } of format_enclosure.
val format_enclosure_of(const val& enclosure, const val& decimals) {
  const bool pair_of_numbers = enclosure.isArray() && enclosure["length"].as<int>() == 2 &&
                               enclosure[0].isNumber() && enclosure[1].isNumber();
  if (!pair_of_numbers) return val("enclosure must be [lo, hi], two numbers");
  const Interval interval{enclosure[0].as<double>(), enclosure[1].as<double>()};
  if (!(interval.lo <= interval.hi)) {
    return val("enclosure must be [lo, hi] with lo <= hi, got [" + shortest_text(interval.lo) +
               ", " + shortest_text(interval.hi) + "]");
  }
  const auto k = decimals_from(decimals);
  if (!k.ok()) return val(k.error());
  const EnclosureText text = format_enclosure(interval, k.value());
  val out = val::object();
  out.set("digits", text.digits ? val(*text.digits) : val::null());
  out.set("lo", text.lo);
  out.set("hi", text.hi);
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
  emscripten::function("formatDown", &accel::wasm::formatted<accel::format_down>);
  emscripten::function("formatUp", &accel::wasm::formatted<accel::format_up>);
  emscripten::function("formatEnclosure", &accel::wasm::format_enclosure_of);
  emscripten::function("mallocInUse", &accel::wasm::malloc_in_use);
}
