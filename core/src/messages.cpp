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

constexpr char kMarkStart = '\x01';
constexpr char kMarkEnd = '\x02';

// The one table of the two notations: a marked symbol not in it reads the
// same in both (J_min, a_des, D, v).
constexpr std::array<std::pair<std::string_view, std::string_view>, 13> kLessonSymbols{{
    {"Jhat", "Ĵ"},
    {"Fhat", "F̂"},
    {"pctJ", "p_J"},
    {"pctB", "p_B"},
    {"Bhat", "B̂"},
    {"rJ", "r_J"},
    {"rB", "r_B"},
    {"tau", "τ"},
    {"sJ", "s_J"},
    {"sB", "s_B"},
    {"sD", "s_D"},
    {"-", "−"},
    {"*", "·"},
}};

std::string_view spelled(std::string_view symbol, Symbols symbols) {
  if (symbols == Symbols::lesson) {
    for (const auto& [ascii, lesson] : kLessonSymbols) {
      if (ascii == symbol) return lesson;
    }
  }
  return symbol;
}

const decimal::Decimal kLargest = decimal::exact(std::numeric_limits<double>::max());

}  // namespace

std::string spelled_out(std::string_view marked, Symbols symbols) {
  std::string out;
  out.reserve(marked.size());
  for (std::size_t at = 0; at < marked.size();) {
    const std::size_t start = marked.find(kMarkStart, at);
    const std::size_t end = marked.find(kMarkEnd, start);
    if (start == std::string::npos || end == std::string::npos) {
      out.append(marked, at);
      break;
    }
    out.append(marked, at, start - at);
    out.append(spelled(marked.substr(start + 1, end - start - 1), symbols));
    at = end + 1;
  }
  return out;
}

std::string mark(std::string_view symbol) {
  std::string out;
  out.reserve(symbol.size() + 2);
  out += kMarkStart;
  out += symbol;
  out += kMarkEnd;
  return out;
}

std::string number(std::string_view text) {
  if (!text.starts_with('-')) return std::string(text);
  return mark("-").append(text.substr(1));
}

std::string with_value(const Quantity& q) {
  std::string text = statement(q);
  if (!q.value.empty()) text.append(" = ").append(number(q.value));
  return text;
}

std::string symbol_of(std::string_view key, bool ranges) {
  // Beyond the box (beyond_box.hpp): F_min, F_max, Fhat (F̂), E, v_m and the
  // percentages pctJ, pctB (p_J, p_B in the lesson's notation).
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 20> kSymbols{{
      {"jHat", "Jhat"},   {"bHat", "Bhat"},  {"rJ", "rJ"},      {"rB", "rB"},
      {"dMax", "D"},      {"jMin", "J_min"}, {"jMax", "J_max"}, {"bMin", "B_min"},
      {"bMax", "B_max"},  {"dMin", "d_min"}, {"v", "v"},        {"aDes", "a_des"},
      {"torque", "tau"},  {"pctJ", "pctJ"},  {"pctB", "pctB"},  {"fcMin", "F_min"},
      {"fcMax", "F_max"}, {"fcHat", "Fhat"}, {"vErr", "E"},     {"vMeasured", "v_m"},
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
  const std::string marked = symbol.empty() ? "" : mark(symbol);
  Quantity q{marked, marked, "", std::nullopt, shortest_text(x), {std::move(key)}, false};
  if (std::isfinite(x)) q.exact = decimal::shortest(x);
  return q;
}

Quantity combined(std::string symbol, const std::vector<Part>& parts) {
  Quantity out{symbol.empty() ? "" : mark(symbol), "", "", decimal::Decimal{}, "", {}, false};
  const bool product = std::any_of(parts.begin(), parts.end(), [](const Part& part) {
    return part.join == Join::times || part.join == Join::divided_by;
  });
  for (const auto& [join, q] : parts) {
    std::string sign;
    switch (join) {
      case Join::first:
        break;
      case Join::plus:
        sign = " + ";
        break;
      case Join::minus:
        sign = " " + mark("-") + " ";
        break;
      case Join::times:
        sign = mark("*");
        break;
      case Join::divided_by:
        sign = "/";
        break;
    }
    // A part reads as its symbol: "N_max/J_min", "(Bhat - B_max)*v".
    const bool bracket_symbol = product && q.symbol.find(' ') != std::string::npos;
    const bool bracket_value = join != Join::first && q.value.starts_with('-');
    out.formula.append(sign).append(bracket_symbol ? "(" + q.symbol + ")" : q.symbol);
    const std::string value = number(q.value);
    out.operands.append(sign);
    if (bracket_value) {
      out.operands.append("(").append(value).append(")");
    } else {
      out.operands.append(value);
    }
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
  out.operands = "|" + (q.operands.empty() ? number(q.value) : q.operands) + "|";
  if (out.exact) {
    out.exact->negative = false;
    out.value = decimal::text(*out.exact);
  } else if (out.value.starts_with('-')) {
    out.value.erase(0, 1);
  }
  return out;
}

Quantity named(std::string symbol, Quantity q) {
  q.symbol = mark(symbol);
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

namespace accel {

std::string InputError::text(Symbols symbols) const {
  return messages::spelled_out(marked, symbols);
}

}  // namespace accel
