// The words of the core's input errors: each names a quantity in the
// lesson's symbols, shows it as the numbers typed and the value they give
// ("J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0"), and carries the API keys
// of the inputs it comes from.
//
// Numbers as typed: a certified decimal as its text; any other input as the
// shortest text that reads back as its double, which is what was typed
// whenever that was a decimal of up to 17 digits. A derived value is worked
// out exactly from those texts (decimal.hpp) and shown as the shortest text
// of its nearest double, so the arithmetic in a message is right as printed.
// For a difference of two inputs its sign is that of the double computation
// (which is what the rule judges): distinct doubles have distinct shortest
// texts, in the same order.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accel/parameters.hpp"
#include "accel/result.hpp"
#include "decimal.hpp"

namespace accel::messages {

// A quantity as a message shows it.
struct Quantity {
  std::string symbol;    // "J_min"; an input's own symbol
  std::string formula;   // "Jhat - rJ"; the symbol again for an input
  std::string operands;  // "1 - 1.2", the formula with its operands' values; "" for an input
  std::optional<decimal::Decimal> exact;  // none for a non-finite input or a quotient
  std::string value;                      // exact as text, or an input's text
  std::vector<std::string> keys;
  bool typed = false;  // some input shown as typed rather than as its double
};

// The text of each parameter by key index (parameter_names()), "" where none
// was typed: certified decimals keep theirs.
using TypedTexts = std::array<std::string, 13>;

// The parameters of a case, read for messages.
class Inputs {
 public:
  explicit Inputs(const ParameterSet& values, const TypedTexts* typed = nullptr)
      : values_(values), typed_(typed) {}

  [[nodiscard]] const ParameterSet& values() const { return values_; }
  // Whether these are a corner of certified intervals around typed numbers,
  // where a rule may fail though the numbers as typed meet it.
  [[nodiscard]] bool certified() const { return typed_ != nullptr; }
  [[nodiscard]] const TypedTexts* typed() const { return typed_; }
  // The same values, each shown as its double rather than as typed.
  [[nodiscard]] Inputs as_doubles() const { return Inputs(values_); }
  [[nodiscard]] bool ranges() const;  // the box given as ranges (jMin, ...)
  // A given parameter as a quantity.
  [[nodiscard]] Quantity input(std::optional<double> ParameterSet::*field) const;

 private:
  ParameterSet values_;
  const TypedTexts* typed_;
};

// The lesson's symbol for a parameter key ("Jhat", "a_des"; dMax is D for
// half-widths, d_max for ranges).
std::string symbol_of(std::string_view key, bool ranges);

// A marked message (InputError::marked) in one notation.
std::string spelled_out(std::string_view marked, Symbols symbols);
// A symbol or an operator marked for InputError::text, which spells it from
// the table of messages.cpp ("Jhat" as Ĵ in the lesson's notation).
std::string mark(std::string_view symbol);
// A number's text with its sign marked (-0.2 as −0.2 in the lesson's notation).
std::string number(std::string_view text);
// "symbol = formula = operands = value", leaving out what repeats.
std::string with_value(const Quantity& q);

// A value with no typed text, e.g. of the selected model ("actual J", key j).
Quantity value(std::string symbol, std::string key, double x);

// How a part joins the parts before it.
enum class Join { first, plus, minus, times, divided_by };
struct Part {
  Join join;
  Quantity quantity;
};
// The parts in order, exactly: "Jhat - rJ", "Jhat*a_des", "N_max/J_min".
Quantity combined(std::string symbol, const std::vector<Part>& parts);
// |q|, shown as "|v|".
Quantity absolute(const Quantity& q);
// The same quantity under another name.
Quantity named(std::string symbol, Quantity q);

// "<quantity> must be <rule>", e.g. rule "> 0" or ">= J_min = 1.2".
InputError must(const Quantity& q, std::string_view rule, std::vector<std::string> more_keys = {});
// "<quantity> is beyond the largest number this lab can hold (about 1.8e308)".
InputError beyond(const Quantity& q);
// For an input that is not finite: beyond for an infinity, "must be a number" for NaN.
InputError not_finite(const Quantity& q, double x);

// A rule that fails at a certified corner but holds for the numbers as
// typed: says both, and that certified bounds must hold at the corner too.
InputError only_as_typed(const Quantity& typed, const Quantity& corner, std::string_view rule);

// How a rule reads and whether it holds for an exact value.
struct Rule {
  std::string_view text;  // "> 0", ">= 0", or "" for "within the largest number"
  bool (*holds)(const decimal::Decimal&);
};
extern const Rule kPositive;
extern const Rule kNonnegative;
extern const Rule kWithinRange;

// The message for a rule that failed at `in`: built by quantity(in), where
// a certified corner whose typed numbers meet the rule says so.
template <class Build>
InputError broken(const Inputs& in, const Rule& rule, Build quantity) {
  const Quantity q = quantity(in);
  // Only a typed number differs from its corner's double.
  if (in.certified() && q.typed && q.exact && rule.holds(*q.exact)) {
    return only_as_typed(q, quantity(in.as_doubles()), rule.text);
  }
  return rule.text.empty() ? beyond(q) : must(q, rule.text);
}

}  // namespace accel::messages
