// The sampled models (model_samples.hpp) for the JS API: one call draws them
// and evaluates them at every state, so the page asks once per redraw for
// 10,000 models, and Node and every browser get the same doubles.
#include <emscripten/bind.h>

#include <string>

#include "accel/model_samples.hpp"
#include "conversions.hpp"

namespace accel::wasm {
namespace {

val intervals_out(const std::vector<Interval>& ranges, double Interval::*end) {
  std::vector<double> ends;
  ends.reserve(ranges.size());
  for (const Interval& range : ranges) ends.push_back(range.*end);
  return copy_out(ends);
}

// spec: [count, seed]; v and a_des: the states, Float64Arrays of one length.
val samples(const val& spec, const std::string& distribution, const val& v, const val& a_des) {
  const auto family = resolve_family(parameter_set(given_parameters()));
  if (!family.ok()) return failure(family);
  const auto [count, seed] = doubles_of<2>(spec);
  const auto checked = sample_spec(count, seed, distribution);
  if (!checked.ok()) return failure(checked);
  const ModelSamples models = sample_models(family.value(), checked.value());
  const auto result =
      sampled_accelerations(family.value(), models, doubles_of(v), doubles_of(a_des));
  if (!result.ok()) return failure(result);
  const SampledAccelerations& sampled = result.value();
  val out = val::object();
  out.set("j", copy_out(models.inertia));
  out.set("b", copy_out(models.damping));
  out.set("d", copy_out(models.disturbance));
  out.set("acceleration", copy_out(sampled.acceleration));
  out.set("sampledLo", intervals_out(sampled.sampled, &Interval::lo));
  out.set("sampledHi", intervals_out(sampled.sampled, &Interval::hi));
  out.set("bandLo", intervals_out(sampled.band, &Interval::lo));
  out.set("bandHi", intervals_out(sampled.band, &Interval::hi));
  out.set("coverage", copy_out(sampled.coverage));
  return out;
}

}  // namespace
}  // namespace accel::wasm

EMSCRIPTEN_BINDINGS(accel_samples) { emscripten::function("samples", &accel::wasm::samples); }
