#pragma once
// The Pareto front of a set of settings: those that no other setting beats on every
// objective at once (lower is better for each). `reel bench error` marks these rows.

#include <vector>

namespace reel {

// points[i] holds the objectives of setting i (all the same length). Returns one flag per
// point: true when no other point is <= on every objective and < on at least one. Equal
// points are all on the front. NaN objectives put a point off the front.
std::vector<bool> pareto_front(const std::vector<std::vector<double>>& points);

// `value` rounded to `digits` significant decimal digits (0, NaN and infinities unchanged).
// An objective compared at this precision lets a difference below it count as a tie, so a
// setting that is much slower for a difference nobody can see is dominated.
double round_significant(double value, int digits);

}  // namespace reel
