// The evenly spaced requests of a sweep, read as a person reads them.
//
// A sweep from -2 to 2 in 201 points is the decimals -2, -1.98, ..., 2, and a
// reader expects each request to be the double nearest to that decimal:
// -1.86, not the -1.8599999999999999 that from + step * i gives. So from and
// to are taken as the decimals they print as (their shortest round-trip
// text), each point's exact value (from (n - 1 - i) + to i) / (n - 1) is a
// ratio of integers, and one IEEE division of exactly represented integers
// rounds it correctly. Where the integers do not fit in 53 bits (endpoints
// of many digits, extreme exponents, millions of points) the grid is
// from + step * i, which is still ordered and ends at to.
#pragma once

#include <vector>

namespace accel {

// points >= 2 requests from `from` to `to` (from < to, both finite, to - from
// finite), non-decreasing, the first exactly from and the last exactly to.
std::vector<double> request_grid(double from, double to, int points);
// The same requests written to grid[0] to grid[points - 1].
void request_grid_into(double from, double to, int points, double* grid);

}  // namespace accel
