#include "messages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "accel/number_text.hpp"

namespace accel::messages {
namespace {

constexpr std::string_view kBeyond =
    "is beyond the largest number this lab can hold (about 1.8e308)";

void add_keys(std::vector<std::string>& keys, const std::vector<std::string>& more) {
  for (const std::string& key : more) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
}

// "symbol = formula = operands", leaving out what repeats.
std::string statement(const Quantity& q) {
  std::string text = q.symbol;
  if (q.formula != q.symbol) text.append(" = ").append(q.formula);
  if (!q.operands.empty() && q.operands != q.formula) text.append(" = ").append(q.operands);
  return text;
}

std::string with_value(const Quantity& q) {
  std::string text = statement(q);
  if (!q.value.empty()) text.append(" = ").append(q.value);
  return text;
}

const decimal::Decimal kLargest = decimal::exact(std::numeric_limits<double>::max());

}  // namespace

std::string symbol_of(std::string_view key, bool ranges) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 13> kSymbols{{
      {"jHat", "Jhat"},
      {"bHat", "Bhat"},
      {"rJ", "rJ"},
      {"rB", "rB"},
      {"dMax", "D"},
      {"jMin", "J_min"},
      {"jMax", "J_max"},
      {"bMin", "B_min"},
      {"bMax", "B_max"},
      {"dMin", "d_min"},
      {"v", "v"},
      {"aDes", "a_des"},
      {"torque", "tau"},
  }};
  if (key == "dMax" && ranges) return "d_max";
  for (const auto& [k, symbol] : kSymbols) {
    if (k == key) return std::string(symbol);
  }
  return std::string(key);
}

bool Inputs::ranges() const {
  return values_.j_min || values_.j_max || values_.b_min || values_.b_max || values_.d_min;
}

Quantity Inputs::input(std::optional<double> ParameterSet::*field) const {
  const auto& names = parameter_names();
  std::size_t index = 0;
  while (names[index].field != field) ++index;
  const std::string_view key = names[index].key;
  Quantity q = value(symbol_of(key, ranges()), std::string(key), *(values_.*field));
  if (typed_ && !(*typed_)[index].empty()) {
    q.value = (*typed_)[index];
    q.exact = decimal::parse(q.value);
    q.typed = true;
  }
  return q;
}

Quantity value(std::string symbol, std::string key, double x) {
  Quantity q{symbol, symbol, "", std::nullopt, shortest_text(x), {std::move(key)}, false};
  if (std::isfinite(x)) q.exact = decimal::shortest(x);
  return q;
}

Quantity combined(std::string symbol, const std::vector<Part>& parts) {
  Quantity out{std::move(symbol), "", "", decimal::Decimal{}, "", {}, false};
  const bool product = std::any_of(parts.begin(), parts.end(), [](const Part& part) {
    return part.join == Join::times || part.join == Join::divided_by;
  });
  for (const auto& [join, q] : parts) {
    const char* sign = "";
    switch (join) {
      case Join::first:
        break;
      case Join::plus:
        sign = " + ";
        break;
      case Join::minus:
        sign = " - ";
        break;
      case Join::times:
        sign = "*";
        break;
      case Join::divided_by:
        sign = "/";
        break;
    }
    // A part reads as its symbol: "N_max/J_min", "(Bhat - B_max)*v".
    const bool bracket_symbol = product && q.symbol.find(' ') != std::string::npos;
    const bool bracket_value = join != Join::first && q.value.starts_with('-');
    out.formula.append(sign).append(bracket_symbol ? "(" + q.symbol + ")" : q.symbol);
    out.operands.append(sign).append(bracket_value ? "(" + q.value + ")" : q.value);
    add_keys(out.keys, q.keys);
    out.typed = out.typed || q.typed;
    if (!out.exact || !q.exact || join == Join::divided_by) {
      out.exact.reset();
    } else if (join == Join::first) {
      out.exact = q.exact;
    } else if (join == Join::times) {
      out.exact = decimal::product(*out.exact, *q.exact);
    } else {
      out.exact =
          decimal::sum(*out.exact, join == Join::minus ? decimal::negated(*q.exact) : *q.exact);
    }
  }
  if (out.symbol.empty()) out.symbol = out.formula;
  if (out.exact) out.value = decimal::text(*out.exact);
  return out;
}

Quantity absolute(const Quantity& q) {
  Quantity out = q;
  out.symbol = "|" + q.symbol + "|";
  out.formula = "|" + q.formula + "|";
  out.operands = "|" + (q.operands.empty() ? q.value : q.operands) + "|";
  if (out.exact) {
    out.exact->negative = false;
    out.value = decimal::text(*out.exact);
  } else if (out.value.starts_with('-')) {
    out.value.erase(0, 1);
  }
  return out;
}

Quantity named(std::string symbol, Quantity q) {
  q.symbol = std::move(symbol);
  return q;
}

InputError must(const Quantity& q, std::string_view rule, std::vector<std::string> more_keys) {
  std::string message = with_value(q);
  message.append(" must be ").append(rule);
  std::vector<std::string> keys = q.keys;
  add_keys(keys, more_keys);
  return {message, keys};
}

InputError beyond(const Quantity& q) {
  std::string message = statement(q);
  message.append(" ").append(kBeyond);
  return {message, q.keys};
}

InputError not_finite(const Quantity& q, double x) {
  if (std::isinf(x)) return beyond(q);
  return {q.symbol + " must be a number, got " + shortest_text(x), q.keys};
}

InputError only_as_typed(const Quantity& typed, const Quantity& corner, std::string_view rule) {
  std::string message = with_value(typed);
  message.append(
      ", but certified bounds must hold for the doubles next to the typed numbers too, which "
      "give ");
  if (rule.empty()) {
    message.append(statement(corner)).append(" ").append(kBeyond);
  } else {
    message.append(with_value(corner)).append("; ").append(corner.symbol).append(" must be ");
    message.append(rule);
  }
  return {message, typed.keys};
}

const Rule kPositive{"> 0", [](const decimal::Decimal& x) { return !x.zero() && !x.negative; }};
const Rule kNonnegative{">= 0", [](const decimal::Decimal& x) { return x.zero() || !x.negative; }};
const Rule kWithinRange{"", [](const decimal::Decimal& x) {
                          decimal::Decimal magnitude = x;
                          magnitude.negative = false;
                          return decimal::compare(magnitude, kLargest) <= 0;
                        }};

}  // namespace accel::messages
