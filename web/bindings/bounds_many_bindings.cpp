// boundsMany for the JS API: many cases in one call, each parameter a value
// for every case or a column of one value a case (heap_blocks.hpp,
// kColumnsSlot), so that a million cases cost one crossing, not a million.
#include <emscripten/emscripten.h>

#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "accel/bounds.hpp"
#include "accel/parameters.hpp"
#include "heap_blocks.hpp"

namespace accel::wasm {
namespace {

// A case's broken rule, named by its index as the CLI names a line.
InputError at_case(std::size_t index, const InputError& error) {
  return InputError{"case " + std::to_string(index) + ": " + error.marked, error.keys};
}

}  // namespace
}  // namespace accel::wasm

// The plain bounds of count cases into the output block: [torque | a_min |
// a_max | worst error], count doubles each, the worst error NaN for a case
// given by its torque; 0 for the first case that breaks a rule (lastFailure()).
extern "C" EMSCRIPTEN_KEEPALIVE int accel_bounds_many(double count) {
  using namespace accel;
  using namespace accel::wasm;
  const auto n = static_cast<std::size_t>(count);
  const auto& block = parameter_block();
  const auto given = static_cast<unsigned>(block[kGivenSlot]);
  const auto columns = static_cast<unsigned>(block[kColumnsSlot]);
  std::array<const double*, kKeys> column{};
  for (std::size_t k = 0; k < kKeys; ++k) {
    if ((columns >> k & 1U) != 0) {
      column[k] = reinterpret_cast<const double*>(static_cast<std::uintptr_t>(block[k]));
    }
  }
  double* out = output_block(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    ParameterSet set;
    for (std::size_t k = 0; k < kKeys; ++k) {
      if ((given >> k & 1U) == 0) continue;
      set.*parameter_names()[k].field = column[k] != nullptr ? column[k][i] : block[k];
    }
    const auto resolved = resolve_case(set);
    if (!resolved.ok()) return failed(at_case(i, resolved.input_error()));
    const auto bounds = acceleration_bounds(resolved.value().family, resolved.value().command);
    if (!bounds.ok()) return failed(at_case(i, bounds.input_error()));
    const AccelerationBounds& b = bounds.value();
    out[i] = b.torque;
    out[n + i] = b.acceleration.lo;
    out[2 * n + i] = b.acceleration.hi;
    out[3 * n + i] = b.worst_error.value_or(std::numeric_limits<double>::quiet_NaN());
  }
  return 1;
}
