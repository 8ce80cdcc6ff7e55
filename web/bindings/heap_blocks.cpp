#include "heap_blocks.hpp"

#include <emscripten/bind.h>
#include <emscripten/emscripten.h>

#include <string>
#include <utility>
#include <vector>

#include "conversions.hpp"

namespace accel::wasm {
namespace {

std::vector<char>& text_block() {
  static std::vector<char> bytes;
  return bytes;
}

InputError& failure_slot() {
  static InputError error;
  return error;
}

// Where the blocks lie (byte offsets into the heap) and the slots of the
// parameter block, read once when the module loads.
val heap_layout() {
  val keys = val::array();
  for (std::size_t i = 0; i < kKeys; ++i) keys.set(i, std::string(parameter_names()[i].key));
  val layout = val::object();
  layout.set("keys", keys);
  layout.set("parameters", heap_offset(parameter_block().data()));
  layout.set("givenSlot", kGivenSlot);
  layout.set("textsSlot", kTextsSlot);
  layout.set("certifiedSlot", kCertifiedSlot);
  layout.set("results", heap_offset(result_block().data()));
  layout.set("resultSlots", kResultSlots);
  return layout;
}

// Read once, then freed, so that memory between calls holds no message.
val last_failure_object() {
  const InputError error = std::move(failure_slot());
  failure_slot() = InputError{};
  return failure(error);
}

}  // namespace

std::array<double, kParameterSlots>& parameter_block() {
  static std::array<double, kParameterSlots> block{};
  return block;
}

std::array<double, kResultSlots>& result_block() {
  static std::array<double, kResultSlots> block{};
  return block;
}

GivenParameters given_parameters() {
  const auto& block = parameter_block();
  GivenParameters parameters{};
  parameters.given = static_cast<unsigned>(block[kGivenSlot]);
  const auto texts = static_cast<unsigned>(block[kTextsSlot]);
  std::size_t at = 0;
  for (std::size_t i = 0; i < kKeys; ++i) {
    if ((texts >> i & 1U) != 0) {
      const auto length = static_cast<std::size_t>(block[i]);
      parameters.texts[i] = std::string(text_block().data() + at, length);
      at += length;
    } else {
      parameters.numbers[i] = block[i];
    }
  }
  // Freed once read, so that memory between calls holds no call's texts.
  if (texts != 0) std::vector<char>().swap(text_block());
  return parameters;
}

bool certified_requested() { return parameter_block()[kCertifiedSlot] != 0; }

int failed(const InputError& error) {
  failure_slot() = error;
  return 0;
}

}  // namespace accel::wasm

// Room for a call's decimal texts, bytes long: the byte offset to write them
// at. It may grow the memory, so the JS side takes its views afresh after it.
extern "C" EMSCRIPTEN_KEEPALIVE double accel_text_block(double bytes) {
  auto& block = accel::wasm::text_block();
  block.resize(static_cast<std::size_t>(bytes));
  return accel::wasm::heap_offset(block.data());
}

EMSCRIPTEN_BINDINGS(accel_heap_blocks) {
  emscripten::function("heapLayout", &accel::wasm::heap_layout);
  emscripten::function("lastFailure", &accel::wasm::last_failure_object);
}
