// The binding's conversions: the parameter block (heap_blocks.hpp) into the
// core's types, the plain values web/api/read-arguments.mjs makes of a
// caller's other arguments (numbers, Float64Arrays) into the core's types, and
// the core's results and input errors into JS values.
//
// Only plain values cross, never a caller's object. Reading those runs no JS
// code (no getter, no Proxy trap), so nothing can throw in here, and a JS
// exception never unwinds through these frames, which would skip their
// destructors and leave the val handles they hold behind.
#pragma once

#include <emscripten/val.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/certified.hpp"
#include "accel/decimal_text.hpp"
#include "accel/parameters.hpp"
#include "accel/result.hpp"
#include "accel/trajectory.hpp"
#include "heap_blocks.hpp"

namespace accel::wasm {

using emscripten::val;

ParameterSet parameter_set(const GivenParameters& parameters);

// In certified mode a number is that double exactly and a string is the
// decimal it spells (decimal_text.hpp). The request keys are read but left
// out where the caller varies the request itself, as the sweep does.
enum class Request { given, varied };
Result<IntervalParameterSet> interval_parameter_set(const GivenParameters& parameters,
                                                    Request request);

// A Float64Array copied into the heap at once, by TypedArray.set.
std::vector<double> doubles_of(const val& array);

// A Float64Array copy of values; a view into the heap would go stale when the memory grows.
val copy_out(const std::vector<double>& values);

template <std::size_t N>
std::array<double, N> doubles_of(const val& array) {
  std::array<double, N> values{};
  val(emscripten::typed_memory_view(N, values.data())).call<void>("set", array);
  return values;
}

// A failure as the JS side expects it: { inputError: message, keys: [...],
// lessonMessage: the message in the lesson's notation }.
val failure(const InputError& error);
template <typename T>
val failure(const Result<T>& result) {
  return failure(result.input_error());
}

// The result objects of the JS API (README.md, "The JS API"). Plain and
// certified bounds share one shape: a certified value is the [lo, hi] of the
// plain one, and certified bounds add tightest and each end's enclosure.
val bounds_object(const AccelerationBounds& bounds, const ModelFamily& family);
val bounds_object(const CertifiedBounds& bounds);
val band_object(const Band& band, bool with_selected);
val response_object(const ModelResponse& response);
val model_object(const JointModel& model);
val trajectory_object(const TrajectoryBounds& bounds);
// { digits (or null), lo, hi } of format_enclosure.
val enclosure_object(const EnclosureText& text);

}  // namespace accel::wasm
