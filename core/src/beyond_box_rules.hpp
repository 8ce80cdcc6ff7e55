// The rules of a beyond-box case (beyond_box.hpp), in their one order:
//  1. which parameters are given: jHat, bHat; one form for J (rJ, pctJ, or
//     jMin with jMax) and for B, two forms naming both keys; dMax (with dMin
//     or alone); exactly one of v and vMeasured; exactly one of aDes and torque;
//  2. each given parameter a finite number, in the key order of beyond_box_names();
//  3. the levels rJ, pctJ, rB, pctB, D (dMax alone), fcMin, fcMax, fcHat,
//     vErr >= 0; the orderings J_max >= J_min, B_max >= B_min,
//     d_max >= d_min, F_max >= F_min; pctJ < 100 and pctB <= 100; J_min > 0,
//     B_min >= 0, Jhat > 0, Bhat >= 0; Jhat in [J_min, J_max] and Bhat in
//     [B_min, B_max] for explicit ends; J_max, B_max within the largest number.
#pragma once

#include <optional>

#include "accel/beyond_box.hpp"
#include "accel/parameters.hpp"
#include "accel/result.hpp"

namespace accel::beyond_box {

enum class RangeForm { half_width, percent, ends };

struct Forms {
  RangeForm inertia;
  RangeForm damping;
  bool disturbance_ends;  // dMin with dMax, else d in [-dMax, dMax]
  bool measured;          // vMeasured given rather than v
};

// Stage 1.
Result<Forms> forms_of(const BeyondBoxParameters& p);
// Stages 2 and 3 for one point of the inputs.
std::optional<InputError> check(const BeyondBoxParameters& p, const Forms& forms);
// Every new key absent or at its default and the box in one of today's forms:
// the case is today's (vMeasured with vErr 0 read as v).
bool is_today(const BeyondBoxParameters& p, const Forms& forms);
ParameterSet today_parameters(const BeyondBoxParameters& p);

}  // namespace accel::beyond_box
