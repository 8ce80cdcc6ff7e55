// Beyond the box (beyond_box.hpp) for the JS API: the same arguments as the
// bounds and sweep bindings (numbers, a bit mask of the keys given, decimal
// texts), over the twenty keys of beyond_box_names(). web/api/beyond-box.mjs
// calls these only when a caller gives one of the new keys, so today's calls
// never come here.
#include <emscripten/bind.h>

#include <string>
#include <type_traits>
#include <vector>

#include "accel/beyond_box.hpp"
#include "conversions.hpp"

namespace accel::wasm {
namespace {

val beyond_box_keys() {
  val keys = val::array();
  for (std::size_t i = 0; i < beyond_box_names().size(); ++i) {
    keys.set(i, std::string(beyond_box_names()[i].key));
  }
  return keys;
}

bool is_given(unsigned given, std::size_t i) { return (given >> i & 1U) != 0; }

// The request keys are left out where the sweep varies the request itself.
enum class Request { given, varied };
bool left_out(Request request, std::string_view key) {
  return request == Request::varied && (key == "aDes" || key == "torque");
}

BeyondBoxParameters plain_parameters(const val& numbers, unsigned given, Request request) {
  const auto values = doubles_of<kBeyondBoxNames>(numbers);
  BeyondBoxParameters p;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const BeyondBoxName& name = beyond_box_names()[i];
    if (is_given(given, i) && !left_out(request, name.key)) p.*name.field = values[i];
  }
  return p;
}

Result<IntervalBeyondBoxParameters> interval_parameters(const val& numbers, unsigned given,
                                                        const val& texts, Request request) {
  const auto values = doubles_of<kBeyondBoxNames>(numbers);
  IntervalBeyondBoxParameters p;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string_view key = beyond_box_names()[i].key;
    if (!is_given(given, i)) continue;
    // Read (a broken decimal is refused) even where the sweep then ignores it.
    IntervalBeyondBoxParameters ignored;
    IntervalBeyondBoxParameters& into = left_out(request, key) ? ignored : p;
    if (const val text = texts[i]; text.isString()) {
      if (auto broken = into.set_decimal(key, text.as<std::string>())) return *broken;
    } else {
      into.set(key, values[i]);
    }
  }
  return p;
}

val pair(Interval i) {
  val out = val::array();
  out.set(0, i.lo);
  out.set(1, i.hi);
  return out;
}

template <class Bounds>
val bounds_object(const Bounds& b) {
  val out = val::object();
  if constexpr (std::is_same_v<Bounds, CertifiedBeyondBoxBounds>) {
    out.set("torque", pair(b.torque));
  } else {
    out.set("torque", b.torque);
  }
  if (b.torque_range) out.set("torqueRange", pair(*b.torque_range));
  out.set("acceleration", pair(b.acceleration));
  if (b.worst_error) out.set("worstError", *b.worst_error);
  val pieces = val::array();
  for (std::size_t i = 0; i < b.pieces.size(); ++i) pieces.set(i, pair(b.pieces[i]));
  out.set("pieces", pieces);
  if constexpr (std::is_same_v<Bounds, CertifiedBeyondBoxBounds>) out.set("tightest", b.tightest);
  return out;
}

val bounds(const val& numbers, unsigned given, const val& texts, bool certified) {
  if (certified) {
    const auto p = interval_parameters(numbers, given, texts, Request::given);
    if (!p.ok()) return failure(p);
    const auto b = certified_beyond_box_bounds(p.value());
    return b.ok() ? bounds_object(b.value()) : failure(b);
  }
  const auto b = beyond_box_bounds(plain_parameters(numbers, given, Request::given));
  return b.ok() ? bounds_object(b.value()) : failure(b);
}

// range: [from, to, points]. Each point's pieces in the compact form of
// docs/js-api.md: { offsets: Uint32Array(n + 1), ends: Float64Array }.
val sweep(const val& numbers, unsigned given, const val& texts, bool certified, const val& range) {
  const auto [from, to, points] = doubles_of<3>(range);
  const auto count = sweep_points(points);
  if (!count.ok()) return failure(count);
  const SweepRange sweep_range{from, to, count.value()};
  Result<BeyondBoxBand> band = InputError{""};
  if (certified) {
    const auto p = interval_parameters(numbers, given, texts, Request::varied);
    if (!p.ok()) return failure(p);
    band = certified_beyond_box_sweep(p.value(), sweep_range);
  } else {
    band = beyond_box_sweep(plain_parameters(numbers, given, Request::varied), sweep_range);
  }
  if (!band.ok()) return failure(band);
  const BeyondBoxBand& b = band.value();
  val out = val::object();
  out.set("aDes", copy_out(b.a_des));
  out.set("lo", copy_out(b.a_min));
  out.set("hi", copy_out(b.a_max));
  val pieces = val::object();
  pieces.set("offsets",
             val(emscripten::typed_memory_view(b.piece_offsets.size(), b.piece_offsets.data()))
                 .call<val>("slice"));
  pieces.set("ends", copy_out(b.piece_ends));
  out.set("pieces", pieces);
  return out;
}

}  // namespace
}  // namespace accel::wasm

EMSCRIPTEN_BINDINGS(accel_beyond_box) {
  emscripten::function("beyondBoxKeys", &accel::wasm::beyond_box_keys);
  emscripten::function("beyondBoxBounds", &accel::wasm::bounds);
  emscripten::function("beyondBoxSweep", &accel::wasm::sweep);
}
