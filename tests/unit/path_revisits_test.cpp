// Guidance paths lose their loops before agents follow them (paper, Pre-Processing).
#include "common/planning/path_revisits.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace corca {
namespace {

TEST(PathRevisits, WaitsAndLoopsAreCut) {
  // A wait at (1,0), a step on to (2,0) and back, then away.
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {1, 0}, {2, 0}, {1, 0}, {1, 1}, {2, 1}};
  const std::vector<Cell> expected = {{0, 0}, {1, 0}, {1, 1}, {2, 1}};
  EXPECT_EQ(withoutRevisits(path), expected);
}

// Through a one-cell gap, a step beyond, back through it and later through once more: one
// crossing is left, and the result is still a 4-connected walk from start to goal.
TEST(PathRevisits, ACorridorCrossedThreeTimesIsCrossedOnce) {
  const std::vector<Cell> path = {{2, 1}, {3, 1}, {4, 1}, {3, 1}, {2, 1},
                                  {2, 0}, {2, 1}, {3, 1}, {4, 1}, {5, 1}};
  const std::vector<Cell> cut = withoutRevisits(path);
  const std::vector<Cell> expected = {{2, 1}, {3, 1}, {4, 1}, {5, 1}};
  EXPECT_EQ(cut, expected);
  for (std::size_t i = 1; i < cut.size(); ++i)
    EXPECT_EQ(std::abs(cut[i].x - cut[i - 1].x) + std::abs(cut[i].y - cut[i - 1].y), 1);
}

TEST(PathRevisits, ASimplePathIsKeptAndEmptyStaysEmpty) {
  const std::vector<Cell> path = {{0, 0}, {0, 1}, {1, 1}};
  EXPECT_EQ(withoutRevisits(path), path);
  EXPECT_TRUE(withoutRevisits({}).empty());
}

}  // namespace
}  // namespace corca
