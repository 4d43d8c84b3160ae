#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/mapf/conflicts.h"

namespace corca {
namespace {

using Paths = std::vector<std::vector<Cell>>;

void expectConflict(const Paths& paths, const std::string& needle) {
  const auto conflict = findConflict(paths);
  ASSERT_TRUE(conflict.has_value()) << "expected a conflict containing '" << needle << "'";
  EXPECT_NE(conflict->find(needle), std::string::npos) << *conflict;
}

TEST(MapfFindConflict, AcceptsDisjointAndFollowingPaths) {
  EXPECT_EQ(findConflict({}), std::nullopt);
  // Agent 1 moves into the cell agent 0 leaves in the same step: allowed in classical MAPF.
  const Paths following = {
      {{1, 0}, {2, 0}, {3, 0}},
      {{0, 0}, {1, 0}, {2, 0}},
  };
  EXPECT_EQ(findConflict(following), std::nullopt);
}

TEST(MapfFindConflict, DetectsVertexConflict) {
  const Paths paths = {
      {{0, 0}, {1, 0}, {2, 0}},
      {{1, 1}, {1, 0}, {1, 1}},
  };
  expectConflict(paths, "vertex conflict: agents 0 and 1 at (1, 0) at time 1");
}

TEST(MapfFindConflict, DetectsSwapConflict) {
  const Paths paths = {
      {{0, 0}, {1, 0}, {2, 0}},
      {{2, 0}, {2, 0}, {1, 0}},
  };
  expectConflict(paths, "swap conflict: agents 0 and 1 exchange (1, 0) and (2, 0) between times 1");
}

TEST(MapfFindConflict, DetectsPassingThroughAParkedAgent) {
  // Agent 0 reaches its goal (1, 0) at time 1 and stays there; agent 1 crosses it at time 3.
  const Paths paths = {
      {{0, 0}, {1, 0}},
      {{4, 0}, {3, 0}, {2, 0}, {1, 0}, {0, 0}},
  };
  expectConflict(paths, "vertex conflict: agents 0 and 1 at (1, 0) at time 3 (one of them parked");
}

TEST(MapfFindConflict, DetectsSwapWithAnAgentThatJustArrived) {
  // Agent 0 steps onto its goal while agent 1 steps the other way: a swap even though agent 0's
  // path ends right there.
  const Paths paths = {
      {{0, 0}, {1, 0}},
      {{1, 0}, {0, 0}, {0, 1}},
  };
  expectConflict(paths, "swap conflict: agents 0 and 1");
}

TEST(MapfFindConflict, ReportsEmptyPaths) {
  expectConflict({{{0, 0}}, {}}, "agent 1 has an empty path");
}

}  // namespace
}  // namespace corca
