#include "conversions.hpp"

#include <string_view>
#include <type_traits>

namespace accel::wasm {
namespace {

bool is_given(const GivenParameters& parameters, std::size_t i) {
  return (parameters.given >> i & 1U) != 0;
}

val pair(Interval range) {
  val pair = val::array();
  pair.set(0, range.lo);
  pair.set(1, range.hi);
  return pair;
}

// A plain value as a number, a certified one as its [lo, hi].
val value_of(double value) { return val(value); }
val value_of(Interval value) { return pair(value); }

const char* end_name(End end) { return end == End::min ? "min" : "max"; }

// A ModelFamily, or the CertifiedBox of certified bounds.
template <typename Box>
val box_object(const Box& box) {
  val out = val::object();
  out.set("inertia", pair(box.inertia));
  out.set("damping", pair(box.damping));
  out.set("disturbance", pair(box.disturbance));
  return out;
}

val ends_pair(const EnclosedEnds& ends) {
  val both = val::array();
  both.set(0, pair(ends.min));
  both.set(1, pair(ends.max));
  return both;
}

// Each end of each certified range enclosed on its own: [[lo, hi], [lo, hi]].
val ends_object(const CertifiedBounds& bounds) {
  val ends = val::object();
  ends.set("numerator", ends_pair(bounds.numerator_ends));
  ends.set("acceleration", ends_pair(bounds.acceleration_ends));
  ends.set("inertia", ends_pair(bounds.box.inertia_ends));
  ends.set("damping", ends_pair(bounds.box.damping_ends));
  ends.set("disturbance", ends_pair(bounds.box.disturbance_ends));
  if (bounds.worst_error_enclosure) ends.set("worstError", pair(*bounds.worst_error_enclosure));
  return ends;
}

// How far each plain end may be from the exact one (bounds.hpp, Accuracy).
val error_bound_object(const Accuracy& accuracy) {
  val out = val::object();
  out.set("numerator", pair({accuracy.numerator.at_min, accuracy.numerator.at_max}));
  out.set("acceleration", pair({accuracy.acceleration.at_min, accuracy.acceleration.at_max}));
  if (accuracy.worst_error) out.set("worstError", *accuracy.worst_error);
  return out;
}

template <typename Bounds, typename Box>
val bounds_object_of(const Bounds& bounds, const Box& box) {
  val candidates = val::array();
  for (std::size_t i = 0; i < bounds.candidates.size(); ++i) {
    const auto& c = bounds.candidates[i];
    val candidate = val::object();
    candidate.set("numerator", end_name(c.numerator));
    candidate.set("inertia", end_name(c.inertia));
    candidate.set("acceleration", value_of(c.acceleration));
    candidate.set("attainsMin", c.attains_min);
    candidate.set("attainsMax", c.attains_max);
    candidates.set(i, candidate);
  }
  val out = val::object();
  out.set("torque", value_of(bounds.torque));
  out.set("numerator", pair(bounds.numerator));
  out.set("acceleration", pair(bounds.acceleration));
  if (bounds.worst_error) out.set("worstError", *bounds.worst_error);
  out.set("candidates", candidates);
  if constexpr (std::is_same_v<Bounds, CertifiedBounds>) out.set("tightest", bounds.tightest);
  out.set("box", box_object(box));
  if constexpr (std::is_same_v<Bounds, CertifiedBounds>) out.set("ends", ends_object(bounds));
  if constexpr (std::is_same_v<Bounds, AccelerationBounds>) {
    out.set("errorBound", error_bound_object(bounds.accuracy));
  }
  return out;
}

val key_array(const std::vector<std::string>& keys) {
  val array = val::array();
  for (std::size_t i = 0; i < keys.size(); ++i) array.set(i, keys[i]);
  return array;
}

}  // namespace

ParameterSet parameter_set(const GivenParameters& parameters) {
  ParameterSet set;
  for (std::size_t i = 0; i < kKeys; ++i) {
    if (is_given(parameters, i)) set.*parameter_names()[i].field = parameters.numbers[i];
  }
  return set;
}

Result<IntervalParameterSet> interval_parameter_set(const GivenParameters& parameters,
                                                    Request request) {
  IntervalParameterSet set;
  IntervalParameterSet left_out;
  for (std::size_t i = 0; i < kKeys; ++i) {
    if (!is_given(parameters, i)) continue;
    const std::string_view key = parameter_names()[i].key;
    const bool varied = request == Request::varied && (key == "aDes" || key == "torque");
    IntervalParameterSet& into = varied ? left_out : set;
    if (const auto text = parameters.texts[i]) {
      if (auto broken = into.set_decimal(key, *text)) return *broken;
    } else {
      into.set(key, parameters.numbers[i]);
    }
  }
  return set;
}

std::vector<double> doubles_of(const val& array) {
  std::vector<double> values(array["length"].as<std::size_t>());
  val(emscripten::typed_memory_view(values.size(), values.data())).call<void>("set", array);
  return values;
}

// A copy: a view into the heap would go stale when the memory grows.
val copy_out(const std::vector<double>& values) {
  return val(emscripten::typed_memory_view(values.size(), values.data())).call<val>("slice");
}

val failure(const InputError& error) {
  val out = val::object();
  out.set("inputError", error.text());
  out.set("lessonMessage", error.text(Symbols::lesson));
  out.set("keys", key_array(error.keys));
  return out;
}

val bounds_object(const AccelerationBounds& bounds, const ModelFamily& family) {
  return bounds_object_of(bounds, family);
}

val bounds_object(const CertifiedBounds& bounds) { return bounds_object_of(bounds, bounds.box); }

val band_object(const Band& band, bool with_selected) {
  val out = val::object();
  out.set("aDes", copy_out(band.a_des));
  out.set("lo", copy_out(band.a_min));
  out.set("hi", copy_out(band.a_max));
  out.set("nominal", copy_out(band.nominal));
  if (with_selected) out.set("selected", copy_out(band.selected));
  return out;
}

val response_object(const ModelResponse& response) {
  val inside = val::object();
  inside.set("inertia", response.inside_box.inertia);
  inside.set("damping", response.inside_box.damping);
  inside.set("disturbance", response.inside_box.disturbance);
  val out = val::object();
  out.set("acceleration", response.acceleration);
  if (response.error) out.set("error", *response.error);
  out.set("insideBox", response.inside_box.all());
  out.set("inside", inside);
  return out;
}

val model_object(const JointModel& model) {
  val out = val::object();
  out.set("j", model.inertia);
  out.set("b", model.damping);
  out.set("d", model.disturbance);
  return out;
}

val enclosure_object(const EnclosureText& text) {
  val out = val::object();
  out.set("digits", text.digits ? val(*text.digits) : val::null());
  out.set("lo", text.lo);
  out.set("hi", text.hi);
  return out;
}

val trajectory_object(const TrajectoryBounds& bounds) {
  val out = val::object();
  out.set("torque", copy_out(bounds.torque));
  out.set("lo", copy_out(bounds.a_min));
  out.set("hi", copy_out(bounds.a_max));
  out.set("worstError", copy_out(bounds.worst_error));
  return out;
}

}  // namespace accel::wasm
