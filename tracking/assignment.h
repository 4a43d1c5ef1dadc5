#pragma once
// Global assignment of measurements to tracks (the Hungarian method, Kuhn-Munkres, O(n^3)):
// the one-to-one matching of rows to columns with the least summed cost, where any row or column
// may stay unmatched at a fixed cost. Used to associate people detected in a frame with people
// tracked, jointly rather than each track taking its nearest detection in turn (which lets the
// first track take a detection that a second one needed more).

#include <vector>

namespace followsim {

// cost[r][c]: cost of matching row r with column c (all rows of equal length). A pair whose cost
// is at least unmatched_cost (e.g. infinity: outside a gate) is never matched; leaving a row or a
// column unmatched costs unmatched_cost / 2 each, so a pair is matched only when its cost is
// below unmatched_cost. Returns, for each row, its column or -1.
std::vector<int> assignMinCost(const std::vector<std::vector<double>>& cost, double unmatched_cost);

}  // namespace followsim
