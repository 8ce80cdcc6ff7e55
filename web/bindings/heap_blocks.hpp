// The blocks of wasm memory that calls read their parameters from and write
// their results to, so that a call passes no JS object: web/api/heap-calls.mjs
// writes a call's parameters into the parameter block, makes one exported call
// with primitive arguments, and reads the result block (docs/js-api.md,
// "How a call crosses into the WebAssembly").
//
// The parameter block, doubles, generated from the core's key table:
//   slot i < kKeys    the value of parameter_names()[i], when given
//   kGivenSlot        bit i set: parameter i is given
//   kTextsSlot        bit i set: parameter i is a decimal text (certified mode):
//                     slot i holds its length in UTF-8 bytes, and the texts
//                     lie one after the other, in key order, in the text block
//   kCertifiedSlot    1 for certified bounds, else 0
//   kColumnsSlot      boundsMany: bit i set: parameter i is a column, slot i
//                     holds its byte offset (in the input block)
// A key that joins the table takes the next slot, and the flags move up with
// it: the JS side reads every index from heapLayout() at load.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>

#include "accel/parameters.hpp"
#include "accel/result.hpp"

namespace accel::wasm {

inline constexpr std::size_t kKeys =
    std::tuple_size_v<std::remove_cvref_t<decltype(parameter_names())>>;
inline constexpr std::size_t kGivenSlot = kKeys;
inline constexpr std::size_t kTextsSlot = kKeys + 1;
inline constexpr std::size_t kCertifiedSlot = kKeys + 2;
inline constexpr std::size_t kColumnsSlot = kKeys + 3;
inline constexpr std::size_t kParameterSlots = kKeys + 4;
// The longest result: certified bounds (web/api/heap-calls.mjs reads it).
inline constexpr std::size_t kResultSlots = 64;

std::array<double, kParameterSlots>& parameter_block();
// Results a call leaves in the heap are read by JS at these byte offsets.
inline double heap_offset(const void* pointer) {
  return static_cast<double>(reinterpret_cast<std::uintptr_t>(pointer));
}
std::array<double, kResultSlots>& result_block();

// A call's arrays, for JS to copy out: doubles of room, left as malloc gives
// them (no zero-fill), until accel_release_blocks frees them; output_block()
// is the last one. Likewise input_block for arrays JS copies in.
double* output_block(std::size_t doubles);
double* output_block();
double* input_block();

// The parameters as the block holds them: bit i of given says whether
// parameter_names()[i] was given; it is then numbers[i], or in certified mode
// the decimal texts[i] where that is set.
struct GivenParameters {
  std::array<double, kKeys> numbers;
  unsigned given;
  std::array<std::optional<std::string>, kKeys> texts;
};

// The block's parameters, with their texts, which the text block then gives up.
GivenParameters given_parameters();
bool certified_requested();

// The last call's broken rule, kept for lastFailure(): a call returns 0 and
// the JS side asks for it, so only a failing call builds a message object.
int failed(const InputError& error);
template <typename T>
int failed(const Result<T>& result) {
  return failed(result.input_error());
}

}  // namespace accel::wasm
