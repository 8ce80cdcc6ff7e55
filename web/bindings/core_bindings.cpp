// The functions the WebAssembly module exports. web/api/index.mjs calls them
// with what web/api/read-arguments.mjs read from the caller's arguments: the
// parameters in the parameter block (heap_blocks.hpp), the rest as numbers or
// Float64Arrays. bounds and sweep, the calls the page makes at every redraw,
// are plain exports with primitive arguments that write the result block;
// the others build their result objects with Embind. Every rule and message
// about the model is the core's.
//
// Nothing here throws: a failure comes back as a value (0 from an export,
// with lastFailure() to read it; conversions.hpp's failure() object from the
// others), which the JS side turns into an AccelInputError. A C++ exception
// would reach JS as a bare number.
#include <emscripten/bind.h>
#include <emscripten/emscripten.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "accel/decimal_text.hpp"
#include "accel/number_text.hpp"
#include "conversions.hpp"

namespace accel::wasm {
namespace {

// Writes doubles into the result block, in the order web/api/heap-calls.mjs reads them.
class ResultWriter {
 public:
  void put(double value) { block_[at_++] = value; }
  void put(Interval range) {
    put(range.lo);
    put(range.hi);
  }
  void put(End end) { put(end == End::min ? 0.0 : 1.0); }
  void put(bool flag) { put(flag ? 1.0 : 0.0); }
  void put(const std::optional<double>& value) {
    put(value.has_value());
    put(value.value_or(0));
  }
  template <typename Box>
  void put_box(const Box& box) {
    put(box.inertia);
    put(box.damping);
    put(box.disturbance);
  }
  void put(const EnclosedEnds& ends) {
    put(ends.min);
    put(ends.max);
  }

 private:
  std::array<double, kResultSlots>& block_ = result_block();
  std::size_t at_ = 0;
};

// What plain and certified bounds share, a value a number or an interval:
// torque, numerator, acceleration, (has, value) of the worst error, the four
// candidates (numerator end, inertia end, acceleration, attainsMin, attainsMax).
template <typename Bounds>
void write_common(ResultWriter& out, const Bounds& bounds) {
  out.put(bounds.torque);
  out.put(bounds.numerator);
  out.put(bounds.acceleration);
  out.put(bounds.worst_error);
  for (const auto& c : bounds.candidates) {
    out.put(c.numerator);
    out.put(c.inertia);
    out.put(c.acceleration);
    out.put(c.attains_min);
    out.put(c.attains_max);
  }
}

// write_common, the box, errorBound (numerator, acceleration, worst error).
void write_bounds(const AccelerationBounds& bounds, const ModelFamily& family) {
  ResultWriter out;
  write_common(out, bounds);
  out.put_box(family);
  const Accuracy& accuracy = bounds.accuracy;
  out.put(Interval{accuracy.numerator.at_min, accuracy.numerator.at_max});
  out.put(Interval{accuracy.acceleration.at_min, accuracy.acceleration.at_max});
  out.put(accuracy.worst_error);
}

// write_common, tightest, the box and the ends (numerator, acceleration,
// inertia, damping, disturbance, and (has, lo, hi) of the worst error's enclosure).
void write_bounds(const CertifiedBounds& bounds) {
  ResultWriter out;
  write_common(out, bounds);
  out.put(bounds.tightest);
  out.put_box(bounds.box);
  out.put(bounds.numerator_ends);
  out.put(bounds.acceleration_ends);
  out.put(bounds.box.inertia_ends);
  out.put(bounds.box.damping_ends);
  out.put(bounds.box.disturbance_ends);
  out.put(bounds.worst_error_enclosure.has_value());
  out.put(bounds.worst_error_enclosure.value_or(Interval{0, 0}));
}

// The sweep varies the request itself, so aDes and torque are ignored (once
// read as numbers, or in certified mode as decimals). The band's length.
Result<std::size_t> band_into_block(const GivenParameters& parameters, bool certified,
                                    const SweepRange& range,
                                    const std::optional<JointModel>& selected) {
  if (certified) {
    const auto set = interval_parameter_set(parameters, Request::varied);
    if (!set.ok()) return set.input_error();
    const auto band = certified_sweep_band(set.value(), range, selected);
    if (!band.ok()) return band.input_error();
    const Band& lines = band.value();
    const std::size_t n = lines.a_des.size();
    double* at = output_block(n * (selected ? 4 : 3));
    for (const auto* line : {&lines.a_des, &lines.a_min, &lines.a_max, &lines.selected}) {
      at = std::copy(line->begin(), line->end(), at);
    }
    return n;
  }
  // A zero torque stands in for the request so that the core still checks the box and v.
  ParameterSet state = parameter_set(parameters);
  state.a_des.reset();
  state.torque = 0;
  const auto resolved = resolve_case(state);
  if (!resolved.ok()) return resolved.input_error();
  double* out = output_block(band_room(range, selected.has_value()));
  return sweep_band_into(resolved.value().family, resolved.value().command.velocity, range,
                         selected, out);
}

// model: [j, b, d].
val actual(const val& model) {
  const auto resolved = resolve_case(parameter_set(given_parameters()));
  if (!resolved.ok()) return failure(resolved);
  const auto [j, b, d] = doubles_of<3>(model);
  const auto response =
      model_response(resolved.value().family, resolved.value().command, JointModel{j, b, d});
  return response.ok() ? response_object(response.value()) : failure(response);
}

// position: [sJ, sB, sD].
val selected_model(const val& position) {
  const auto family = resolve_family(parameter_set(given_parameters()));
  if (!family.ok()) return failure(family);
  const auto [s_j, s_b, s_d] = doubles_of<3>(position);
  const auto model = model_at(family.value(), {s_j, s_b, s_d});
  return model.ok() ? model_object(model.value()) : failure(model);
}

// The samples give v and aDes, so those of the parameters are ignored, as in sweep.
val trajectory(const val& v, const val& a_des) {
  const auto family = resolve_family(parameter_set(given_parameters()));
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

// The bounds of the parameter block's case, plain or certified, into the
// result block (write_bounds); 0 for a broken rule (lastFailure()).
extern "C" EMSCRIPTEN_KEEPALIVE int accel_bounds() {
  using namespace accel;
  using namespace accel::wasm;
  const GivenParameters parameters = given_parameters();
  if (certified_requested()) {
    const auto set = interval_parameter_set(parameters, Request::given);
    if (!set.ok()) return failed(set);
    const auto result = certified_bounds(set.value());
    if (!result.ok()) return failed(result);
    write_bounds(result.value());
    return 1;
  }
  const auto resolved = resolve_case(parameter_set(parameters));
  if (!resolved.ok()) return failed(resolved);
  const auto& [family, command] = resolved.value();
  const auto result = acceleration_bounds(family, command);
  if (!result.ok()) return failed(result);
  write_bounds(result.value(), family);
  return 1;
}

// The band over a_des at the parameter block's v; with_model != 0 adds the
// line of the model (j, b, d). The result block then holds the band's length
// n and the byte offset of the output block: [a_des | a_min | a_max |
// selected], n doubles each (sweep_band_into); 0 for a broken rule (lastFailure()).
extern "C" EMSCRIPTEN_KEEPALIVE int accel_sweep(double from, double to, double points,
                                                int with_model, double j, double b, double d) {
  using namespace accel;
  using namespace accel::wasm;
  const auto count = sweep_points(points);
  if (!count.ok()) return failed(count);
  std::optional<JointModel> selected;
  if (with_model != 0) selected = JointModel{j, b, d};
  const auto band = band_into_block(given_parameters(), certified_requested(),
                                    {from, to, count.value()}, selected);
  if (!band.ok()) return failed(band);
  result_block()[0] = static_cast<double>(band.value());
  result_block()[1] = heap_offset(output_block());
  return 1;
}

EMSCRIPTEN_BINDINGS(accel_core) {
  using namespace accel::wasm;
  emscripten::function("actual", &actual);
  emscripten::function("selectedModel", &selected_model);
  emscripten::function("trajectory", &trajectory);
  emscripten::function("formatDown", &formatted<accel::format_down>);
  emscripten::function("formatUp", &formatted<accel::format_up>);
  emscripten::function("formatEnclosure", &format_enclosure_of);
  emscripten::function("mallocInUse", &malloc_in_use);
}
