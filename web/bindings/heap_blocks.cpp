#include "heap_blocks.hpp"

#include <emscripten/bind.h>
#include <emscripten/emscripten.h>

#include <memory>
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

std::unique_ptr<double[]>& output_array() {
  static std::unique_ptr<double[]> block;
  return block;
}

std::unique_ptr<double[]>& input_array() {
  static std::unique_ptr<double[]> block;
  return block;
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
  layout.set("columnsSlot", kColumnsSlot);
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

double* output_block(std::size_t doubles) {
  output_array().reset(new double[doubles]);
  return output_array().get();
}

double* output_block() { return output_array().get(); }
double* input_block() { return input_array().get(); }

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

// Room for doubles JS copies in (boundsMany's columns): its byte offset. It
// may grow the memory, as accel_text_block may.
extern "C" EMSCRIPTEN_KEEPALIVE double accel_input_block(double doubles) {
  auto& block = accel::wasm::input_array();
  block.reset(new double[static_cast<std::size_t>(doubles)]);
  return accel::wasm::heap_offset(block.get());
}

// The byte offset of the last call's output block.
extern "C" EMSCRIPTEN_KEEPALIVE double accel_output_offset() {
  return accel::wasm::heap_offset(accel::wasm::output_block());
}

// Frees a call's arrays once JS has copied them, so that memory between calls
// holds none (a sweep of 10^7 points holds 0.4 GB).
extern "C" EMSCRIPTEN_KEEPALIVE void accel_release_blocks() {
  accel::wasm::output_array().reset();
  accel::wasm::input_array().reset();
}

EMSCRIPTEN_BINDINGS(accel_heap_blocks) {
  emscripten::function("heapLayout", &accel::wasm::heap_layout);
  emscripten::function("lastFailure", &accel::wasm::last_failure_object);
}
