// The lesson's default case typed as decimals, as --certified reads its
// defaults and the page passes its typed numbers: the real 0.2, not the double.
#pragma once

#include <gtest/gtest.h>

#include <utility>

#include "accel/certified.hpp"

namespace accel::test {

inline IntervalParameterSet lesson_decimals(const char* a_des = "1") {
  IntervalParameterSet p;
  for (const auto& [key, text] : {std::pair{"jHat", "1"},
                                  {"bHat", "0.2"},
                                  {"rJ", "0.2"},
                                  {"rB", "0.1"},
                                  {"dMax", "0.2"},
                                  {"v", "1"},
                                  {"aDes", a_des}}) {
    EXPECT_FALSE(p.set_decimal(key, text));
  }
  return p;
}

}  // namespace accel::test
