#include "tracking/assignment.h"

#include <cmath>
#include <limits>

namespace followsim {

std::vector<int> assignMinCost(const std::vector<std::vector<double>>& cost, double unmatched_cost) {
  const int rows = static_cast<int>(cost.size());
  const int cols = rows ? static_cast<int>(cost[0].size()) : 0;
  if (rows == 0 || cols == 0) return std::vector<int>(rows, -1);
  // Finite stand-ins, so that the potentials stay finite: a forbidden pair costs more than
  // leaving both its ends unmatched ever can.
  const double leave = std::isfinite(unmatched_cost) ? 0.5 * unmatched_cost : 1e12;
  const double forbidden = 4 * leave + 1;
  // Square problem of size rows + cols: the extra columns are "row r unmatched" (only for row r),
  // the extra rows "column c unmatched" (only for column c); extra meets extra at no cost.
  const int n = rows + cols;
  auto at = [&](int r, int c) {
    if (r < rows && c < cols) {
      const double v = cost[r][c];
      return std::isfinite(v) && v < 2 * leave ? v : forbidden;
    }
    if (r < rows) return c - cols == r ? leave : forbidden;
    if (c < cols) return r - rows == c ? leave : forbidden;
    return 0.0;
  };
  // Potentials u (rows), v (columns) and the column -> row matching, 1-based with 0 a sentinel.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> match(n + 1, 0), way(n + 1, 0);
  for (int r = 1; r <= n; ++r) {
    match[0] = r;
    int c0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[c0] = true;
      const int r0 = match[c0];
      double delta = inf;
      int c1 = 0;
      for (int c = 1; c <= n; ++c) {
        if (used[c]) continue;
        const double reduced = at(r0 - 1, c - 1) - u[r0] - v[c];
        if (reduced < minv[c]) {
          minv[c] = reduced;
          way[c] = c0;
        }
        if (minv[c] < delta) {
          delta = minv[c];
          c1 = c;
        }
      }
      for (int c = 0; c <= n; ++c) {
        if (used[c]) {
          u[match[c]] += delta;
          v[c] -= delta;
        } else {
          minv[c] -= delta;
        }
      }
      c0 = c1;
    } while (match[c0] != 0);
    do {
      const int c1 = way[c0];
      match[c0] = match[c1];
      c0 = c1;
    } while (c0 != 0);
  }
  std::vector<int> out(rows, -1);
  for (int c = 1; c <= cols; ++c) {
    const int r = match[c] - 1;
    if (r < rows && at(r, c - 1) < forbidden) out[r] = c - 1;
  }
  return out;
}

}  // namespace followsim
