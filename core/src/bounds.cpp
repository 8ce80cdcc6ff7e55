#include "accel/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <string>
#include <string_view>

#include "accel/number_text.hpp"
#include "request_grid.hpp"

namespace accel {
namespace {

// A broken rule reads "<rule>, got <value>", e.g. "rJ must be >= 0, got -0.1".
// Its text is made only when it is broken: every call checks a dozen rules,
// and making their strings up front cost a hundred times the bound itself.
std::optional<InputError> unless(bool holds, std::string_view rule, double value) {
  if (holds) return std::nullopt;
  std::string message(rule);
  message.append(", got ").append(shortest_text(value));
  return InputError{message};
}

// The same for a rule whose text is composed, e.g. to quote a number.
template <std::invocable RuleText>
std::optional<InputError> unless(bool holds, RuleText rule, double value) {
  if (holds) return std::nullopt;
  return unless(false, rule(), value);
}

std::optional<InputError> unless_finite(std::string_view name, double value) {
  return unless(
      std::isfinite(value), [&] { return std::string(name).append(" must be finite"); }, value);
}

template <typename... Checks>
std::optional<InputError> first_broken(Checks... checks) {
  std::optional<InputError> broken;
  // Fold over the checks in order, keeping the first that failed.
  ((broken = broken ? broken : checks()), ...);
  return broken;
}

std::optional<InputError> check_range(std::string_view lo_name, std::string_view hi_name,
                                      Interval range) {
  return first_broken([&] { return unless_finite(lo_name, range.lo); },
                      [&] { return unless_finite(hi_name, range.hi); },
                      [&] {
                        return unless(
                            range.lo <= range.hi,
                            [&] {
                              std::string rule(hi_name);
                              rule.append(" must be >= ").append(lo_name).append(" = ");
                              return rule.append(shortest_text(range.lo));
                            },
                            range.hi);
                      });
}

std::optional<InputError> check_model(const JointModel& model) {
  return first_broken(
      [&] { return unless_finite("actual J", model.inertia); },
      [&] { return unless_finite("actual B", model.damping); },
      [&] { return unless_finite("actual d", model.disturbance); },
      [&] { return unless(model.inertia > 0, "actual J must be > 0", model.inertia); },
      [&] { return unless(model.damping >= 0, "actual B must be >= 0", model.damping); });
}

bool contains(Interval range, double value) { return range.lo <= value && value <= range.hi; }

double acceleration_of(const JointModel& model, double torque, double velocity) {
  return (torque - model.damping * velocity + model.disturbance) / model.inertia;
}

// -1 gives the lower end, +1 the upper end exactly, 0 the centre.
double at_position(Interval range, double position) {
  if (position == 1) return range.hi;
  if (position == -1) return range.lo;
  const double centre = range.lo / 2 + range.hi / 2;
  const double half_width = range.hi / 2 - range.lo / 2;
  // Rounding may step an ulp past an end; the model must stay in the box.
  return std::clamp(centre + position * half_width, range.lo, range.hi);
}

// The request a at which a numerator endpoint Jhat a + Bhat v + offset is zero,
// offset being that endpoint's value at zero torque.
double zero_crossing(const ModelFamily& family, double velocity, double offset) {
  return -(family.b_hat * velocity + offset) / family.j_hat;
}

// How far a computed zero crossing may lie from the exact one: a few roundings
// of the largest term that enters it. A grid point within this of a kink is
// that kink, so the band holds it once (-0.3, not also -0.30000000000000004).
double crossing_slack(const ModelFamily& family, double velocity) {
  const double damping = std::max(std::abs(family.damping.lo), std::abs(family.damping.hi));
  const double disturbance =
      std::max(std::abs(family.disturbance.lo), std::abs(family.disturbance.hi));
  const double terms =
      std::abs(family.b_hat * velocity) + damping * std::abs(velocity) + disturbance;
  return 8 * std::numeric_limits<double>::epsilon() * terms / family.j_hat;
}

// The evenly spaced requests and the kinks between them, in order. The grid
// is sorted already (rounding is monotone), so each kink goes in at its place
// instead of sorting the whole.
std::vector<double> band_requests(const ModelFamily& family, double velocity,
                                  const SweepRange& range) {
  std::vector<double> a_des = request_grid(range.from, range.to, range.points);
  a_des.reserve(range.points + 2);
  const Interval zero_torque_numerator = numerator_range(family, 0, velocity);
  const double slack = crossing_slack(family, velocity);
  for (const double kink : {zero_crossing(family, velocity, zero_torque_numerator.lo),
                            zero_crossing(family, velocity, zero_torque_numerator.hi)}) {
    if (!(kink > range.from && kink < range.to)) continue;
    const auto at = std::lower_bound(a_des.begin(), a_des.end(), kink);
    const bool on_grid = *at - kink <= slack || kink - *(at - 1) <= slack;
    if (!on_grid) a_des.insert(at, kink);
  }
  // Neighbouring requests may round to the same double.
  a_des.erase(std::unique(a_des.begin(), a_des.end()), a_des.end());
  return a_des;
}

InputError out_of_range_at(double a_des) {
  return InputError{"the band is out of double range at a_des = " + shortest_text(a_des)};
}

std::optional<InputError> check_points(double points) {
  return first_broken(
      [&] { return unless(points >= 2, "sweep points must be >= 2", points); },
      [&] {
        return unless(
            points <= kMaxSweepPoints,
            [] { return "sweep points must be <= " + std::to_string(kMaxSweepPoints); }, points);
      });
}

}  // namespace

Result<ModelFamily> family_from_half_widths(const HalfWidths& w) {
  const ModelFamily family{w.j_hat,
                           w.b_hat,
                           {w.j_hat - w.r_j, w.j_hat + w.r_j},
                           {w.b_hat - w.r_b, w.b_hat + w.r_b},
                           {-w.d_max, w.d_max}};
  const auto broken = first_broken(
      [&] { return unless_finite("Jhat", w.j_hat); },
      [&] { return unless_finite("Bhat", w.b_hat); }, [&] { return unless_finite("rJ", w.r_j); },
      [&] { return unless_finite("rB", w.r_b); }, [&] { return unless_finite("D", w.d_max); },
      [&] { return unless(w.r_j >= 0, "rJ must be >= 0", w.r_j); },
      [&] { return unless(w.r_b >= 0, "rB must be >= 0", w.r_b); },
      [&] { return unless(w.d_max >= 0, "D must be >= 0", w.d_max); },
      [&] {
        return unless(family.inertia.lo > 0, "J_min = Jhat - rJ must be > 0", family.inertia.lo);
      },
      [&] {
        return unless(family.damping.lo >= 0, "B_min = Bhat - rB must be >= 0", family.damping.lo);
      },
      [&] { return unless_finite("J_max = Jhat + rJ", family.inertia.hi); },
      [&] { return unless_finite("B_max = Bhat + rB", family.damping.hi); });
  if (broken) return *broken;
  return family_from_ranges(family);
}

Result<ModelFamily> family_from_ranges(const ModelFamily& f) {
  const auto broken =
      first_broken([&] { return unless_finite("Jhat", f.j_hat); },
                   [&] { return unless_finite("Bhat", f.b_hat); },
                   [&] { return check_range("J_min", "J_max", f.inertia); },
                   [&] { return check_range("B_min", "B_max", f.damping); },
                   [&] { return check_range("d_min", "d_max", f.disturbance); },
                   [&] { return unless(f.inertia.lo > 0, "J_min must be > 0", f.inertia.lo); },
                   [&] { return unless(f.damping.lo >= 0, "B_min must be >= 0", f.damping.lo); },
                   [&] { return unless(f.j_hat > 0, "Jhat must be > 0", f.j_hat); },
                   [&] { return unless(f.b_hat >= 0, "Bhat must be >= 0", f.b_hat); });
  if (broken) return *broken;
  return f;
}

Result<Command> nominal_command(const ModelFamily& family, double velocity, double a_des) {
  const double torque = nominal_torque(family, velocity, a_des);
  const auto broken = first_broken(
      [&] { return unless_finite("v", velocity); }, [&] { return unless_finite("a_des", a_des); },
      [&] { return unless_finite("tau = Jhat a_des + Bhat v", torque); });
  if (broken) return *broken;
  return Command{velocity, torque, a_des};
}

Result<Command> applied_torque(double velocity, double torque) {
  const auto broken = first_broken([&] { return unless_finite("v", velocity); },
                                   [&] { return unless_finite("tau", torque); });
  if (broken) return *broken;
  return Command{velocity, torque, std::nullopt};
}

Result<AccelerationBounds> acceleration_bounds(const ModelFamily& family, const Command& command) {
  AccelerationBounds bounds{};
  bounds.torque = command.torque;
  bounds.numerator = numerator_range(family, command.torque, command.velocity);
  bounds.acceleration = acceleration_range(family, bounds.numerator);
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
  const auto broken = first_broken([&] { return unless_finite("N_min", bounds.numerator.lo); },
                                   [&] { return unless_finite("N_max", bounds.numerator.hi); },
                                   [&] { return unless_finite("a_min", bounds.acceleration.lo); },
                                   [&] { return unless_finite("a_max", bounds.acceleration.hi); });
  if (broken) return InputError{broken->message + " (out of double range)"};
  if (command.a_des) {
    bounds.worst_error = worst_error(bounds.acceleration, *command.a_des);
  }
  return bounds;
}

Result<ModelResponse> model_response(const ModelFamily& family, const Command& command,
                                     const JointModel& model) {
  if (auto broken = check_model(model)) return *broken;
  ModelResponse response{};
  response.acceleration = acceleration_of(model, command.torque, command.velocity);
  if (auto broken = unless_finite("actual a", response.acceleration)) {
    return InputError{broken->message + " (out of double range)"};
  }
  if (command.a_des) response.error = response.acceleration - *command.a_des;
  response.inside_box = {contains(family.inertia, model.inertia),
                         contains(family.damping, model.damping),
                         contains(family.disturbance, model.disturbance)};
  return response;
}

Result<JointModel> model_at(const ModelFamily& family, const BoxPosition& position) {
  const auto in_unit_range = [](std::string_view name, double s) {
    return unless(
        s >= -1 && s <= 1, [&] { return std::string(name).append(" must be in [-1, 1]"); }, s);
  };
  const auto broken = first_broken([&] { return in_unit_range("sJ", position.inertia); },
                                   [&] { return in_unit_range("sB", position.damping); },
                                   [&] { return in_unit_range("sD", position.disturbance); });
  if (broken) return *broken;
  return JointModel{at_position(family.inertia, position.inertia),
                    at_position(family.damping, position.damping),
                    at_position(family.disturbance, position.disturbance)};
}

std::optional<InputError> band_lines(const ModelFamily& family, double velocity,
                                     const SweepRange& range,
                                     const std::optional<JointModel>& selected, Band& band) {
  const auto broken = first_broken(
      [&] { return unless_finite("v", velocity); },
      [&] { return unless_finite("sweep from", range.from); },
      [&] { return unless_finite("sweep to", range.to); },
      [&] {
        return unless(
            range.from < range.to,
            [&] {
              return std::string("sweep to must be > sweep from = ") + shortest_text(range.from);
            },
            range.to);
      },
      [&] { return unless_finite("sweep to - from", range.to - range.from); },
      [&] { return check_points(range.points); },
      [&] { return selected ? check_model(*selected) : std::nullopt; });
  if (broken) return broken;

  band.a_des = band_requests(family, velocity, range);
  band.nominal = band.a_des;
  if (!selected) return std::nullopt;
  const std::vector<double>& a_des = band.a_des;
  const JointModel model = *selected;
  band.selected.resize(a_des.size());
  for (std::size_t i = 0; i < a_des.size(); ++i) {
    band.selected[i] = acceleration_of(model, nominal_torque(family, velocity, a_des[i]), velocity);
  }
  // Checked after the loop, which keeps it free of branches.
  for (std::size_t i = 0; i < a_des.size(); ++i) {
    if (!std::isfinite(band.selected[i])) return out_of_range_at(a_des[i]);
  }
  return std::nullopt;
}

Result<Band> sweep_band(const ModelFamily& family, double velocity, const SweepRange& range,
                        const std::optional<JointModel>& selected) {
  Band band;
  if (auto broken = band_lines(family, velocity, range, selected, band)) return *broken;
  const std::vector<double>& a_des = band.a_des;
  const std::size_t n = a_des.size();
  band.a_min.resize(n);
  band.a_max.resize(n);
  // A copy the output stores cannot alias, so the loop need not reload it.
  const ModelFamily f = family;
  for (std::size_t i = 0; i < n; ++i) {
    const double torque = nominal_torque(f, velocity, a_des[i]);
    const Interval a = acceleration_range(f, numerator_range(f, torque, velocity));
    band.a_min[i] = a.lo;
    band.a_max[i] = a.hi;
  }
  // Checked after the loop, which keeps it free of branches.
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(band.a_min[i]) || !std::isfinite(band.a_max[i])) {
      return out_of_range_at(a_des[i]);
    }
  }
  return band;
}

Result<int> sweep_points(double points) {
  if (!(std::isfinite(points) && std::trunc(points) == points)) {
    return *unless(false, "sweep points must be an integer", points);
  }
  if (auto broken = check_points(points)) return *broken;
  return static_cast<int>(points);
}

}  // namespace accel
