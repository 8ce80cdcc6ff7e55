// The rules of a case in their one order, over inputs that may carry their
// typed text (messages.hpp). parameters.hpp's resolve_case and the public
// builders of bounds.hpp go through here, and so do certified bounds, at
// each corner of their intervals, with the typed decimals for the messages.
//
// The order, which every front end reports in since all of them call it:
//  1. which parameters are given (missing ones, the two box forms mixed,
//     aDes with torque), in the key order of parameter_names();
//  2. each given parameter a finite number, in key order;
//  3. the box: the signs of rJ, rB, D, then J_min > 0, B_min >= 0, then J_max
//     and B_max within the largest number; for ranges the orderings
//     J_max >= J_min, B_max >= B_min, d_max >= d_min, then J_min > 0,
//     B_min >= 0, Jhat > 0, Bhat >= 0;
//  4. the command: Jhat a_des, Bhat v and tau within the largest number;
//  5. (acceleration_bounds) each end's terms, N, a and the worst error within it.
#pragma once

#include <optional>
#include <string_view>

#include "accel/bounds.hpp"
#include "accel/parameters.hpp"
#include "accel/result.hpp"
#include "messages.hpp"

namespace accel::validation {

// Stage 2.
std::optional<InputError> finite_inputs(const messages::Inputs& in);
// Stages 2 and 3 for the box parameters given (of one form, all present).
Result<ModelFamily> family(const messages::Inputs& in);
// Stages 2 and 4; `in` holds v and aDes or torque (and jHat, bHat for the messages).
Result<Command> command(const messages::Inputs& in, const ModelFamily& family);
// A parameter's decimal text as the tightest interval of doubles around it,
// refused (naming the key) if it is no decimal or beyond the doubles.
Result<Interval> decimal_parameter(std::string_view key, std::string_view text);
// Stages 1 to 4.
Result<ModelFamily> resolve_family(const messages::Inputs& in);
Result<Case> resolve_case(const messages::Inputs& in);

}  // namespace accel::validation
