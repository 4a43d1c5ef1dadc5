#include "tracking/assignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

namespace followsim {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

TEST(Assignment, TakesTheJointBestNotEachRowsNearest) {
  // Row 0's nearest column is 0, but row 1 needs column 0 far more: greedy in row order pays
  // 1 + 10, the joint assignment 2 + 1.5.
  const std::vector<int> m = assignMinCost({{1, 2}, {1.5, 10}}, 100);
  EXPECT_EQ(m, (std::vector<int>{1, 0}));
}

TEST(Assignment, LeavesPairsAtOrAboveTheUnmatchedCostApart) {
  EXPECT_EQ(assignMinCost({{kInf, 5}}, 4), (std::vector<int>{-1}));
  EXPECT_EQ(assignMinCost({{kInf, 5}}, 6), (std::vector<int>{1}));
  EXPECT_EQ(assignMinCost({{kInf, kInf}}, kInf), (std::vector<int>{-1}));
  // Matching both pairs costs 3 + 3; leaving them costs 2 * 4 / 2 each.
  EXPECT_EQ(assignMinCost({{3, kInf}, {kInf, 3}}, 4), (std::vector<int>{0, 1}));
  EXPECT_EQ(assignMinCost({{5, kInf}, {kInf, 5}}, 4), (std::vector<int>{-1, -1}));
}

TEST(Assignment, HandlesEmptyAndRectangularProblems) {
  EXPECT_TRUE(assignMinCost({}, 1).empty());
  EXPECT_EQ(assignMinCost({{}, {}}, 1), (std::vector<int>{-1, -1}));
  EXPECT_EQ(assignMinCost({{3}, {1}, {2}}, 10), (std::vector<int>{-1, 0, -1}));
  EXPECT_EQ(assignMinCost({{3, 1, 2}}, 10), (std::vector<int>{1}));
}

// The least total cost over every partial matching, by enumeration.
double bruteForce(const std::vector<std::vector<double>>& cost, double unmatched) {
  const std::size_t rows = cost.size(), cols = cost[0].size();
  std::vector<bool> used(cols, false);
  std::function<double(std::size_t)> best = [&](std::size_t r) -> double {
    if (r == rows) {
      double open = 0;
      for (bool u : used) open += u ? 0 : 0.5 * unmatched;
      return open;
    }
    double b = 0.5 * unmatched + best(r + 1);
    for (std::size_t c = 0; c < cols; ++c) {
      if (used[c] || !(cost[r][c] < unmatched)) continue;
      used[c] = true;
      b = std::min(b, cost[r][c] + best(r + 1));
      used[c] = false;
    }
    return b;
  };
  return best(0);
}

TEST(Assignment, MatchesExhaustiveSearchOnRandomProblems) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(0, 10);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t rows = 1 + trial % 5, cols = 1 + (trial / 5) % 4;
    std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
    for (auto& row : cost)
      for (auto& v : row) v = value(rng) < 2 ? kInf : value(rng);
    const double unmatched = 8;
    const std::vector<int> m = assignMinCost(cost, unmatched);
    ASSERT_EQ(m.size(), rows);
    double total = 0;
    std::vector<bool> used(cols, false);
    for (std::size_t r = 0; r < rows; ++r) {
      if (m[r] < 0) {
        total += 0.5 * unmatched;
        continue;
      }
      ASSERT_FALSE(used[m[r]]) << "column matched twice";
      used[m[r]] = true;
      ASSERT_LT(cost[r][m[r]], unmatched);
      total += cost[r][m[r]];
    }
    for (bool u : used) total += u ? 0 : 0.5 * unmatched;
    EXPECT_NEAR(total, bruteForce(cost, unmatched), 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace followsim
