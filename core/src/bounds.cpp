#include "accel/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "accel/number_text.hpp"
#include "decimal.hpp"
#include "expansion.hpp"
#include "messages.hpp"
#include "request_grid.hpp"
#include "validation.hpp"

namespace accel {
namespace {

using messages::absolute;
using messages::beyond;
using messages::broken;
using messages::combined;
using messages::Inputs;
using messages::Join;
using messages::kNonnegative;
using messages::kPositive;
using messages::kWithinRange;
using messages::must;
using messages::not_finite;
using messages::Quantity;
using P = ParameterSet;
using Field = std::optional<double> P::*;

constexpr double kUnit = 0x1p-53;                                    // u
constexpr double kTiny = std::numeric_limits<double>::denorm_min();  // eta

bool finite(double x) { return std::isfinite(x); }

// The quantities of a case as messages name them (validation.hpp), in the
// form the box and the command were given in.
class Quantities {
 public:
  explicit Quantities(const Inputs& in) : in_(in), ranges_(in.ranges()) {}

  [[nodiscard]] Quantity input(Field f) const { return in_.input(f); }
  [[nodiscard]] Quantity j_min() const {
    return ranges_ ? input(&P::j_min) : difference("J_min", &P::j_hat, &P::r_j, Join::minus);
  }
  [[nodiscard]] Quantity j_max() const {
    return ranges_ ? input(&P::j_max) : difference("J_max", &P::j_hat, &P::r_j, Join::plus);
  }
  [[nodiscard]] Quantity b_min() const {
    return ranges_ ? input(&P::b_min) : difference("B_min", &P::b_hat, &P::r_b, Join::minus);
  }
  [[nodiscard]] Quantity b_max() const {
    return ranges_ ? input(&P::b_max) : difference("B_max", &P::b_hat, &P::r_b, Join::plus);
  }
  [[nodiscard]] Quantity product(Field x, Field y) const {
    return combined("", {{Join::first, input(x)}, {Join::times, input(y)}});
  }
  [[nodiscard]] Quantity torque() const {
    return combined("tau", {{Join::first, product(&P::j_hat, &P::a_des)},
                            {Join::plus, product(&P::b_hat, &P::velocity)}});
  }

  // The W v term of N at one end: W v is least for N_min, greatest for N_max.
  [[nodiscard]] Quantity w_v(End end) const {
    const Quantity v = input(&P::velocity);
    if (!nominal()) return combined("", {{Join::first, damping_at(end)}, {Join::times, v}});
    if (!ranges_) return combined("", {{Join::first, input(&P::r_b)}, {Join::times, absolute(v)}});
    const Quantity w =
        combined("", {{Join::first, input(&P::b_hat)}, {Join::minus, damping_at(end)}});
    return combined("", {{Join::first, w}, {Join::times, v}});
  }
  // N at one end, as the lesson's error form: Jhat a_des + (Bhat - B) v + d,
  // or tau - B v + d for a given torque.
  [[nodiscard]] Quantity numerator(End end) const {
    const bool low = end == End::min;
    const Quantity t0 = nominal() ? product(&P::j_hat, &P::a_des) : input(&P::torque);
    const Join w_join = !nominal() ? Join::minus : (!ranges_ && low ? Join::minus : Join::plus);
    const Join d_join = !ranges_ && low ? Join::minus : Join::plus;
    const Quantity d = input(ranges_ && low ? &P::d_min : &P::d_max);
    return combined(low ? "N_min" : "N_max", {{Join::first, t0}, {w_join, w_v(end)}, {d_join, d}});
  }
  // a_min = N_min / J_max for N_min >= 0, else N_min / J_min; a_max the other way.
  [[nodiscard]] Quantity acceleration(End end, bool numerator_nonnegative) const {
    const bool low = end == End::min;
    const Quantity j = (low == numerator_nonnegative) ? j_max() : j_min();
    return combined(low ? "a_min" : "a_max",
                    {{Join::first, numerator(end)}, {Join::divided_by, j}});
  }

 private:
  [[nodiscard]] bool nominal() const { return in_.values().a_des.has_value(); }
  // The B that makes W v least at N_min: B_max for v >= 0, else B_min.
  [[nodiscard]] Quantity damping_at(End end) const {
    const bool b_max = (end == End::min) == (*in_.values().velocity >= 0);
    return b_max ? this->b_max() : b_min();
  }
  [[nodiscard]] Quantity difference(std::string symbol, Field x, Field y, Join join) const {
    return combined(std::move(symbol), {{Join::first, input(x)}, {join, input(y)}});
  }

  const Inputs& in_;
  bool ranges_;
};

// A box as named parameters, for the rules and their messages.
ParameterSet box_parameters(const HalfWidths& w) {
  ParameterSet p;
  p.j_hat = w.j_hat;
  p.b_hat = w.b_hat;
  p.r_j = w.r_j;
  p.r_b = w.r_b;
  p.d_max = w.d_max;
  return p;
}

ParameterSet box_parameters(const BoxRanges& r) {
  ParameterSet p;
  p.j_hat = r.j_hat;
  p.b_hat = r.b_hat;
  p.j_min = r.inertia.lo;
  p.j_max = r.inertia.hi;
  p.b_min = r.damping.lo;
  p.b_max = r.damping.hi;
  p.d_min = r.disturbance.lo;
  p.d_max = r.disturbance.hi;
  return p;
}

// The parameters a family and a command came from, for messages: with
// half-widths rJ, rB and D are the mismatches' upper ends exactly.
ParameterSet parameters_of(const ModelFamily& f, const Command& c) {
  ParameterSet p =
      f.form == BoxForm::half_widths
          ? box_parameters(HalfWidths{f.j_hat, f.b_hat, f.inertia_mismatch.hi,
                                      f.damping_mismatch.hi, f.disturbance.hi})
          : box_parameters(BoxRanges{f.j_hat, f.b_hat, f.inertia, f.damping, f.disturbance});
  p.velocity = c.velocity;
  if (c.a_des) {
    p.a_des = c.a_des;
  } else {
    p.torque = c.torque;
  }
  return p;
}

// Quantities for messages are made only for a broken rule: making them for
// every call cost more than the bound itself.
std::optional<InputError> check_model(const JointModel& model) {
  const auto j = [&] { return messages::value("actual J", "j", model.inertia); };
  const auto b = [&] { return messages::value("actual B", "b", model.damping); };
  if (!finite(model.inertia)) return not_finite(j(), model.inertia);
  if (!finite(model.damping)) return not_finite(b(), model.damping);
  if (!finite(model.disturbance)) {
    return not_finite(messages::value("actual d", "d", model.disturbance), model.disturbance);
  }
  if (!(model.inertia > 0)) return must(j(), "> 0");
  if (!(model.damping >= 0)) return must(b(), ">= 0");
  return std::nullopt;
}

bool contains(Interval range, double value) { return range.lo <= value && value <= range.hi; }

// -1 gives the lower end, +1 the upper end exactly, 0 the centre.
double at_position(Interval range, double position) {
  if (position == 1) return range.hi;
  if (position == -1) return range.lo;
  const double centre = range.lo / 2 + range.hi / 2;
  const double half_width = range.hi / 2 - range.lo / 2;
  // Rounding may step an ulp past an end; the model must stay in the box.
  return std::clamp(centre + position * half_width, range.lo, range.hi);
}

// How far a computed zero crossing may lie from the exact one: a few roundings
// of the largest term that enters it. A grid point within this of a kink is
// that kink, so the band holds it once (0.3, not also 0.30000000000000004).
double crossing_slack(const ModelFamily& family, double velocity) {
  const Interval w = family.damping_mismatch;
  const double terms = std::max(std::abs(w.lo), std::abs(w.hi)) * std::abs(velocity) +
                       std::max(std::abs(family.disturbance.lo), std::abs(family.disturbance.hi));
  return 8 * std::numeric_limits<double>::epsilon() * terms / family.j_hat;
}

// Of a computed kink and its two neighbouring doubles, the one with the
// fewest significant digits: all three lie within crossing_slack of the exact
// crossing, and the band is evaluated at whichever is chosen, so the choice
// only decides what a reader sees. The default box's kink, the exact sum of
// the doubles 0.1 and 0.2, lies halfway between 0.3 and 0.30000000000000004;
// rounding alone gives the even one, this gives 0.3.
double readable_neighbour(double kink) {
  if (!std::isfinite(kink)) return kink;
  double best = kink;
  std::size_t best_digits = decimal::shortest(kink).digits.size();
  for (const double next : {std::nextafter(kink, -HUGE_VAL), std::nextafter(kink, HUGE_VAL)}) {
    if (!std::isfinite(next)) continue;
    const std::size_t digits = decimal::shortest(next).digits.size();
    if (digits < best_digits) {
      best = next;
      best_digits = digits;
    }
  }
  return best;
}

// The request a = -(W v + d)/Jhat where an end of N = Jhat a + W v + d is
// zero, with W v + d summed without rounding error (error-free
// transformations, expansion.hpp) so that one rounding remains before the
// division, then read as readable_neighbour says.
// Only a kink within [from, to] is read so: readable_neighbour moves it by one
// double at most, so one outside can only stay outside, and reading it takes
// shortest round trips, which cost tens of microseconds in WebAssembly
// (printf of long doubles in software), more than the rest of a sweep.
double zero_crossing(const ModelFamily& family, double w, double velocity, double d,
                     const SweepRange& range) {
  const double product = w * velocity;
  if (!exact::within_window(w, velocity, product)) return -(product + d) / family.j_hat;
  const auto [p, p_error] = exact::two_product(w, velocity);
  const auto [sum, sum_error] = exact::two_sum(p, d);
  const double kink = -(sum + (sum_error + p_error)) / family.j_hat;
  return kink >= range.from && kink <= range.to ? readable_neighbour(kink) : kink;
}

// The evenly spaced requests (request_grid.hpp) and the kinks between them,
// in order, written to out (room for range.points + 2): their count. The grid
// is sorted already, so each kink goes in at its place instead of sorting the
// whole. N_min and N_max are Jhat a + (W v + d), zero at a = -(W v + d)/Jhat.
std::size_t band_requests_into(const ModelFamily& family, double velocity, const SweepRange& range,
                               double* out) {
  request_grid_into(range.from, range.to, range.points, out);
  double* end = out + range.points;
  const Interval w = family.damping_mismatch;
  const Interval d = family.disturbance;
  // N_min takes W's end that makes W v least, N_max the other.
  const double w_min = velocity >= 0 ? w.lo : w.hi;
  const double w_max = velocity >= 0 ? w.hi : w.lo;
  const double slack = crossing_slack(family, velocity);
  for (const double kink : {zero_crossing(family, w_min, velocity, d.lo, range),
                            zero_crossing(family, w_max, velocity, d.hi, range)}) {
    if (!(kink > range.from && kink < range.to)) continue;
    double* at = std::lower_bound(out, end, kink);
    const bool on_grid = *at - kink <= slack || kink - *(at - 1) <= slack;
    if (on_grid) continue;
    std::copy_backward(at, end, end + 1);
    *at = kink;
    ++end;
  }
  // Neighbouring requests may round to the same double.
  return static_cast<std::size_t>(std::unique(out, end) - out);
}

std::vector<double> band_requests(const ModelFamily& family, double velocity,
                                  const SweepRange& range) {
  std::vector<double> a_des(static_cast<std::size_t>(range.points) + 2);
  a_des.resize(band_requests_into(family, velocity, range, a_des.data()));
  return a_des;
}

// A band's request as the sweep's: from and to take the place of aDes.
InputError at_band_request(double a_des, const InputError& error) {
  InputError out{
      "the band at a_des = " + messages::number(shortest_text(a_des)) + ": " + error.marked, {}};
  for (const std::string& key : error.keys) {
    if (key != "aDes") out.keys.push_back(key);
  }
  out.keys.insert(out.keys.end(), {"from", "to"});
  return out;
}

// The sweep's count rules, for an int or a JS number alike.
std::optional<InputError> check_points(double points) {
  const auto quantity = [&] { return messages::value("sweep points", "points", points); };
  if (!(points >= 2)) return must(quantity(), ">= 2");
  if (!(points <= kMaxSweepPoints))
    return must(quantity(), "<= " + std::to_string(kMaxSweepPoints));
  return std::nullopt;
}

// Why the band has no a_min or a_max at one request: that request's own error.
InputError band_error(const ModelFamily& family, double velocity, double a_des) {
  const auto command = nominal_command(family, velocity, a_des);
  return at_band_request(a_des, command.ok()
                                    ? acceleration_bounds(family, command.value()).input_error()
                                    : command.input_error());
}

// Why a bound has no value: every quantity it reports within the largest
// double, each named at its first step beyond it (validation.hpp, stage 5).
// N and a carry a non-finite step through, so they are all there is to check.
InputError bounds_error(const ModelFamily& family, const Command& command,
                        const AccelerationBounds& bounds, double w_v_min, double w_v_max) {
  const ParameterSet parameters = parameters_of(family, command);
  const Inputs in(parameters);
  const Quantities q(in);
  const std::array<std::pair<End, Interval>, 2> ends{
      {{End::min, {w_v_min, bounds.numerator.lo}}, {End::max, {w_v_max, bounds.numerator.hi}}}};
  for (const auto& [end, values] : ends) {
    if (!finite(values.lo)) return beyond(q.w_v(end));
    if (!finite(values.hi)) return beyond(q.numerator(end));
  }
  if (!finite(bounds.acceleration.lo)) {
    return beyond(q.acceleration(End::min, bounds.numerator.lo >= 0));
  }
  if (!finite(bounds.acceleration.hi)) {
    return beyond(q.acceleration(End::max, bounds.numerator.hi >= 0));
  }
  const double a_des = *command.a_des;
  const bool low = !finite(bounds.acceleration.lo - a_des);
  const Quantity end = messages::named(
      low ? "a_min" : "a_max",
      messages::value("", "", low ? bounds.acceleration.lo : bounds.acceleration.hi));
  Quantity difference = combined("", {{Join::first, end}, {Join::minus, q.input(&P::a_des)}});
  // a_des is among a_min's keys already, through Jhat a_des.
  difference.keys = q.acceleration(low ? End::min : End::max,
                                   (low ? bounds.numerator.lo : bounds.numerator.hi) >= 0)
                        .keys;
  return beyond(messages::named("worst error", absolute(difference)));
}

}  // namespace

namespace validation {

std::optional<InputError> finite_inputs(const Inputs& in) {
  for (const ParameterName& name : parameter_names()) {
    const auto& x = in.values().*name.field;
    if (x && !finite(*x)) return not_finite(in.input(name.field), *x);
  }
  return std::nullopt;
}

Result<ModelFamily> family(const Inputs& in) {
  if (auto broken_input = finite_inputs(in)) return *broken_input;
  const ParameterSet& p = in.values();
  const Quantities q(in);
  const auto input = [](Field f) { return [f](const Inputs& i) { return i.input(f); }; };
  if (in.ranges()) {
    const ModelFamily f{*p.j_hat,
                        *p.b_hat,
                        {*p.j_min, *p.j_max},
                        {*p.b_min, *p.b_max},
                        {*p.d_min, *p.d_max},
                        {*p.j_hat - *p.j_max, *p.j_hat - *p.j_min},
                        {*p.b_hat - *p.b_max, *p.b_hat - *p.b_min},
                        BoxForm::ranges};
    // Rounding to doubles keeps the order of decimals, so an ordering that
    // fails at a certified corner fails for the numbers as typed too.
    const auto ordered = [&](Field hi, Field lo, const char* lo_key) -> std::optional<InputError> {
      if (*(p.*hi) >= *(p.*lo)) return std::nullopt;
      return must(q.input(hi), ">= " + messages::with_value(q.input(lo)), {lo_key});
    };
    if (auto e = ordered(&P::j_max, &P::j_min, "jMin")) return *e;
    if (auto e = ordered(&P::b_max, &P::b_min, "bMin")) return *e;
    if (auto e = ordered(&P::d_max, &P::d_min, "dMin")) return *e;
    if (!(f.inertia.lo > 0)) return broken(in, kPositive, input(&P::j_min));
    if (!(f.damping.lo >= 0)) return broken(in, kNonnegative, input(&P::b_min));
    if (!(f.j_hat > 0)) return broken(in, kPositive, input(&P::j_hat));
    if (!(f.b_hat >= 0)) return broken(in, kNonnegative, input(&P::b_hat));
    return f;
  }
  const double j_hat = *p.j_hat, b_hat = *p.b_hat;
  const double r_j = *p.r_j, r_b = *p.r_b, d_max = *p.d_max;
  const ModelFamily f{j_hat,
                      b_hat,
                      {j_hat - r_j, j_hat + r_j},
                      {b_hat - r_b, b_hat + r_b},
                      {-d_max, d_max},
                      {-r_j, r_j},
                      {-r_b, r_b},
                      BoxForm::half_widths};
  if (!(r_j >= 0)) return broken(in, kNonnegative, input(&P::r_j));
  if (!(r_b >= 0)) return broken(in, kNonnegative, input(&P::r_b));
  if (!(d_max >= 0)) return broken(in, kNonnegative, input(&P::d_max));
  const auto derived = [](auto quantity) {
    return [quantity](const Inputs& i) { return (Quantities(i).*quantity)(); };
  };
  if (!(f.inertia.lo > 0)) return broken(in, kPositive, derived(&Quantities::j_min));
  if (!(f.damping.lo >= 0)) return broken(in, kNonnegative, derived(&Quantities::b_min));
  if (!finite(f.inertia.hi)) return broken(in, kWithinRange, derived(&Quantities::j_max));
  if (!finite(f.damping.hi)) return broken(in, kWithinRange, derived(&Quantities::b_max));
  return f;
}

Result<Command> command(const Inputs& in, const ModelFamily& family) {
  if (auto broken_input = finite_inputs(in)) return *broken_input;
  const ParameterSet& p = in.values();
  const double velocity = *p.velocity;
  if (!p.a_des) return Command{velocity, *p.torque, std::nullopt};
  const double a_des = *p.a_des;
  const double request_term = family.j_hat * a_des;
  const double damping_term = family.b_hat * velocity;
  const double torque = request_term + damping_term;
  const auto product = [](Field x, Field y) {
    return [x, y](const Inputs& i) { return Quantities(i).product(x, y); };
  };
  if (!finite(request_term)) return broken(in, kWithinRange, product(&P::j_hat, &P::a_des));
  if (!finite(damping_term)) return broken(in, kWithinRange, product(&P::b_hat, &P::velocity));
  if (!finite(torque)) {
    return broken(in, kWithinRange, [](const Inputs& i) { return Quantities(i).torque(); });
  }
  return Command{velocity, torque, a_des};
}

}  // namespace validation

Result<ModelFamily> family_from_half_widths(const HalfWidths& w) {
  return validation::family(Inputs(box_parameters(w)));
}

Result<ModelFamily> family_from_ranges(const BoxRanges& r) {
  return validation::family(Inputs(box_parameters(r)));
}

Result<Command> nominal_command(const ModelFamily& family, double velocity, double a_des) {
  ParameterSet p;
  p.j_hat = family.j_hat;
  p.b_hat = family.b_hat;
  p.velocity = velocity;
  p.a_des = a_des;
  return validation::command(Inputs(p), family);
}

Result<Command> applied_torque(double velocity, double torque) {
  ParameterSet p;
  p.velocity = velocity;
  p.torque = torque;
  if (auto broken_input = validation::finite_inputs(Inputs(p))) return *broken_input;
  return Command{velocity, torque, std::nullopt};
}

Result<AccelerationBounds> acceleration_bounds(const ModelFamily& family, const Command& command) {
  const double v = command.velocity;
  // W = Bhat - B under the nominal command, -B for a given torque.
  const Interval w =
      command.a_des ? family.damping_mismatch : Interval{-family.damping.hi, -family.damping.lo};
  const double t0 = command.a_des ? family.j_hat * *command.a_des : command.torque;
  AccelerationBounds bounds{};
  bounds.torque = command.torque;
  bool worst_in_error_form = true;
  if (command.a_des) {  // the trajectory's evaluation, for the same bits
    const NominalBound b = nominal_bound(family, v, *command.a_des);
    bounds.numerator = b.numerator;
    bounds.acceleration = b.acceleration;
    worst_in_error_form = finite(b.worst_error);
    bounds.worst_error =
        worst_in_error_form ? b.worst_error : direct_worst_error(b.acceleration, *command.a_des);
  } else {
    bounds.numerator = numerator_range(t0, error_terms(w, family.disturbance, v));
    bounds.acceleration = acceleration_range(family, bounds.numerator);
  }
  int index = 0;
  for (const End n : {End::min, End::max}) {
    for (const End j : {End::min, End::max}) {
      const double numerator = n == End::min ? bounds.numerator.lo : bounds.numerator.hi;
      const double inertia = j == End::min ? family.inertia.lo : family.inertia.hi;
      const double value = numerator / inertia;
      bounds.candidates[index++] = {n, j, value, value == bounds.acceleration.lo,
                                    value == bounds.acceleration.hi};
    }
  }

  const double w_v_min = std::min(w.lo * v, w.hi * v);
  const double w_v_max = std::max(w.lo * v, w.hi * v);
  if (!finite(w_v_min) || !finite(w_v_max) || !finite(bounds.acceleration.lo) ||
      !finite(bounds.acceleration.hi) || (bounds.worst_error && !finite(*bounds.worst_error))) {
    return bounds_error(family, command, bounds, w_v_min, w_v_max);
  }

  // The bounds on their rounding errors (bounds.hpp, Accuracy), each term
  // scaled before it is summed so that the sum cannot overflow.
  const double j_min = family.inertia.lo;
  const auto scaled_sum = [](double k, std::initializer_list<double> terms) {
    double sum = 0;
    for (const double t : terms) sum += k * kUnit * std::abs(t);
    return sum;
  };
  const std::array<double, 2> w_v_end{w_v_min, w_v_max};
  const std::array<double, 2> d_end{family.disturbance.lo, family.disturbance.hi};
  std::array<double, 2> numerator_error{};
  std::array<double, 2> acceleration_error{};
  for (std::size_t e = 0; e < 2; ++e) {
    numerator_error[e] = scaled_sum(5, {t0, w_v_end[e], d_end[e]}) + 2 * kTiny;
    acceleration_error[e] =
        (scaled_sum(8, {t0, w_v_end[e], d_end[e]}) + 3 * kTiny) / j_min + 2 * kTiny;
  }
  bounds.accuracy.numerator = {numerator_error[0], numerator_error[1]};
  bounds.accuracy.acceleration = {acceleration_error[0], acceleration_error[1]};
  if (command.a_des) {
    const double a_des = *command.a_des;
    const Interval m = family.inertia_mismatch;
    const double request = std::max(std::abs(m.lo), std::abs(m.hi)) * a_des;
    double worst_terms = 0;
    for (std::size_t e = 0; e < 2; ++e) {
      worst_terms = std::max(worst_terms, scaled_sum(16, {request, w_v_end[e], d_end[e]}));
    }
    // Where worst_error fell back on a - a_des: the ends' errors and one rounding.
    bounds.accuracy.worst_error = worst_in_error_form
                                      ? (worst_terms + 4 * kTiny) / j_min + 2 * kTiny
                                      : std::max(acceleration_error[0], acceleration_error[1]) +
                                            2 * kUnit * *bounds.worst_error + kTiny;
  }
  return bounds;
}

Result<ModelResponse> model_response(const ModelFamily& family, const Command& command,
                                     const JointModel& model) {
  if (auto broken_model = check_model(model)) return *broken_model;
  const double v = command.velocity;
  ModelResponse response{};
  response.acceleration =
      command.a_des ? model_acceleration(family, model, v, *command.a_des)
                    : (command.torque + (model.disturbance - model.damping * v)) / model.inertia;
  if (!finite(response.acceleration)) {
    // A rule about the model as a whole: no one component's key.
    return InputError{
        "the selected model's acceleration is beyond the largest number this lab "
        "can hold (about 1.8e308)",
        {}};
  }
  if (command.a_des) {
    const double a_des = *command.a_des;
    // a - a_des in the error form, ((Jhat - J) a_des + (Bhat - B) v + d) / J.
    const double error = ((family.j_hat - model.inertia) * a_des +
                          ((family.b_hat - model.damping) * v + model.disturbance)) /
                         model.inertia;
    response.error = finite(error) ? error : response.acceleration - a_des;
  }
  response.inside_box = {contains(family.inertia, model.inertia),
                         contains(family.damping, model.damping),
                         contains(family.disturbance, model.disturbance)};
  return response;
}

Result<JointModel> model_at(const ModelFamily& family, const BoxPosition& position) {
  for (const auto& [symbol, s] : {std::pair{"sJ", position.inertia},
                                  {"sB", position.damping},
                                  {"sD", position.disturbance}}) {
    if (!(s >= -1 && s <= 1))
      return must(messages::value(symbol, symbol, s), "in [" + messages::number("-1") + ", 1]");
  }
  return JointModel{at_position(family.inertia, position.inertia),
                    at_position(family.damping, position.damping),
                    at_position(family.disturbance, position.disturbance)};
}

namespace {

// The checks of v, the range and the selected model that every band makes first.
std::optional<InputError> check_band(double velocity, const SweepRange& range,
                                     const std::optional<JointModel>& selected) {
  const auto from = [&] { return messages::value("sweep from", "from", range.from); };
  const auto to = [&] { return messages::value("sweep to", "to", range.to); };
  if (!finite(velocity)) return not_finite(messages::value("v", "v", velocity), velocity);
  if (!finite(range.from)) return not_finite(from(), range.from);
  if (!finite(range.to)) return not_finite(to(), range.to);
  if (!(range.from < range.to)) return must(to(), "> " + messages::with_value(from()), {"from"});
  if (!finite(range.to - range.from)) {
    return beyond(combined("", {{Join::first, to()}, {Join::minus, from()}}));
  }
  if (auto broken = check_points(range.points)) return broken;
  if (selected) return check_model(*selected);
  return std::nullopt;
}

// The selected model's line over a_des[0..n) into out; each value is checked
// in the loop that computes it, without a branch, so the loop still vectorizes.
std::optional<InputError> selected_line_into(const ModelFamily& family, double velocity,
                                             const JointModel& model,
                                             const double* __restrict a_des, std::size_t n,
                                             double* __restrict out) {
  const ModelFamily f = family;
  bool broken = false;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = model_acceleration(f, model, velocity, a_des[i]);
    broken |= !finite(out[i]);
  }
  if (!broken) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    if (finite(out[i])) continue;
    return at_band_request(a_des[i], {"the selected model's acceleration is beyond the largest "
                                      "number this lab can hold (about 1.8e308)",
                                      {}});
  }
  return std::nullopt;
}

// sweep_band_into after check_band.
Result<std::size_t> checked_band_into(const ModelFamily& family, double velocity,
                                      const SweepRange& range,
                                      const std::optional<JointModel>& selected, double* out) {
  const std::size_t n = band_requests_into(family, velocity, range, out);
  const double* __restrict a_des = out;
  double* __restrict a_min = out + n;
  double* __restrict a_max = out + 2 * n;
  // A copy the output stores cannot alias, so the loop need not reload it.
  const ModelFamily f = family;
  const Interval terms = nominal_error_terms(f, velocity);
  bool broken = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Interval a = acceleration_range(f, numerator_range(f.j_hat * a_des[i], terms));
    a_min[i] = a.lo;
    a_max[i] = a.hi;
    broken |= !(finite(a.lo) && finite(a.hi));
  }
  if (broken) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!finite(a_min[i]) || !finite(a_max[i])) return band_error(family, velocity, a_des[i]);
    }
  }
  // The band's own rules first: where both break, the cause is in the box or
  // the command (Jhat*a_des beyond the doubles), not in the selected model.
  if (selected) {
    if (auto bad = selected_line_into(family, velocity, *selected, a_des, n, out + 3 * n)) {
      return *bad;
    }
  }
  return n;
}

}  // namespace

std::optional<InputError> band_lines(const ModelFamily& family, double velocity,
                                     const SweepRange& range,
                                     const std::optional<JointModel>& selected, Band& band) {
  if (auto broken = check_band(velocity, range, selected)) return broken;
  band.a_des = band_requests(family, velocity, range);
  band.nominal = band.a_des;
  return selected ? selected_line(family, velocity, *selected, band) : std::nullopt;
}

std::optional<InputError> selected_line(const ModelFamily& family, double velocity,
                                        const JointModel& model, Band& band) {
  band.selected.resize(band.a_des.size());
  return selected_line_into(family, velocity, model, band.a_des.data(), band.a_des.size(),
                            band.selected.data());
}

std::size_t band_room(const SweepRange& range, bool with_selected) {
  return (static_cast<std::size_t>(range.points) + 2) * (with_selected ? 4 : 3);
}

Result<std::size_t> sweep_band_into(const ModelFamily& family, double velocity,
                                    const SweepRange& range,
                                    const std::optional<JointModel>& selected, double* out) {
  if (auto broken = check_band(velocity, range, selected)) return *broken;
  return checked_band_into(family, velocity, range, selected, out);
}

Result<Band> sweep_band(const ModelFamily& family, double velocity, const SweepRange& range,
                        const std::optional<JointModel>& selected) {
  if (auto broken = check_band(velocity, range, selected)) return *broken;
  std::vector<double> out(band_room(range, selected.has_value()));
  const auto count = checked_band_into(family, velocity, range, selected, out.data());
  if (!count.ok()) return count.input_error();
  const auto n = static_cast<std::ptrdiff_t>(count.value());
  const auto line = [&](std::ptrdiff_t k) {
    return std::vector<double>(out.begin() + k * n, out.begin() + (k + 1) * n);
  };
  Band band{line(0), line(1), line(2), line(0), selected ? line(3) : std::vector<double>{}};
  return band;
}

Result<int> sweep_points(double points) {
  if (!(std::isfinite(points) && std::trunc(points) == points)) {
    return must(messages::value("sweep points", "points", points), "an integer");
  }
  if (auto broken = check_points(points)) return *broken;
  return static_cast<int>(points);
}

}  // namespace accel
