#include <gtest/gtest.h>

#include <vector>

#include "common/mapf/mapf_graph.h"
#include "common/mapf/reservation_table.h"
#include "common/mapf/sipp.h"
#include "tests/unit/test_grids.h"

namespace corca::mapf {
namespace {

using test::gridFromRows;

TEST(MapfReservationTable, TracksStaysParkingAndSwaps) {
  const Grid grid = gridFromRows({"....."});
  ReservationTable table(grid.cellCount());
  // Agent 7 waits on cell 1 for times 1..3, then parks on cell 2 from time 4.
  const std::vector<int> path = {0, 1, 1, 1, 2};
  table.add(7, path);
  EXPECT_EQ(table.occupant(0, 0), 7);
  EXPECT_EQ(table.occupant(0, 1), -1);
  EXPECT_EQ(table.occupant(1, 2), 7);
  EXPECT_EQ(table.occupant(2, 3), -1);
  EXPECT_EQ(table.occupant(2, 1000), 7);
  EXPECT_EQ(table.lastPass(1), 3);
  EXPECT_EQ(table.parkedFrom(2), 4);
  EXPECT_FALSE(table.canMove(2, 1, 3));  // agent 7 steps 1 -> 2 meanwhile: a swap
  EXPECT_TRUE(table.canMove(0, 1, 3));   // following agent 7 off cell 1
  EXPECT_FALSE(table.canMove(3, 2, 3));  // cell 2 is taken from time 4 on

  const auto iv = table.safeIntervalFrom(1, 0);
  ASSERT_TRUE(iv.has_value());
  EXPECT_EQ(iv->begin, 0);
  EXPECT_EQ(iv->end, 0);
  const auto later = table.safeIntervalFrom(1, 2);
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->begin, 4);
  EXPECT_EQ(later->end, ReservationTable::kNever);
  const auto parked = table.safeIntervalFrom(2, 1);
  ASSERT_TRUE(parked.has_value());
  EXPECT_EQ(parked->begin, 1);
  EXPECT_EQ(parked->end, 3);
  EXPECT_FALSE(table.safeIntervalFrom(2, 4).has_value());

  table.remove(7, path);
  for (int v = 0; v < grid.cellCount(); ++v) {
    EXPECT_EQ(table.occupant(v, 2), -1);
    EXPECT_EQ(table.parkedFrom(v), ReservationTable::kNever);
    EXPECT_EQ(table.lastPass(v), -1);
  }
}

TEST(MapfSipp, FindsTheShortestPathInAnEmptyTable) {
  const Grid grid = gridFromRows({
      "....",
      ".@@.",
      "....",
  });
  const MapfGraph graph(grid);
  const ReservationTable table(grid.cellCount());
  const std::vector<int> goal = test::cellIds(grid, {{3, 2}});
  const DistanceTables dist(graph, goal);
  Sipp sipp(graph);
  const SippResult r = sipp.plan(table, dist.table(0), grid.index({0, 0}), goal[0], 100, 1000);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.path.size(), 6U);
  EXPECT_EQ(r.path.front(), grid.index({0, 0}));
  EXPECT_EQ(r.path.back(), goal[0]);
}

TEST(MapfSipp, WaitsForACrossingAgentInsteadOfSwapping) {
  // The other agent comes down the corridor towards us and leaves through the pocket.
  const Grid grid = gridFromRows({
      "@@.@@",
      ".....",
  });
  const MapfGraph graph(grid);
  ReservationTable table(grid.cellCount());
  table.add(0, test::cellIds(grid, {{4, 1}, {3, 1}, {2, 1}, {2, 0}}));
  const std::vector<int> goal = test::cellIds(grid, {{4, 1}});
  const DistanceTables dist(graph, goal);
  Sipp sipp(graph);
  const SippResult r = sipp.plan(table, dist.table(0), grid.index({0, 1}), goal[0], 100, 1000);
  ASSERT_TRUE(r.found);
  for (std::size_t t = 0; t < r.path.size(); ++t) {
    EXPECT_EQ(table.occupant(r.path[t], static_cast<int>(t)), -1) << "time " << t;
    if (t + 1 < r.path.size()) {
      EXPECT_TRUE(table.canMove(r.path[t], r.path[t + 1], static_cast<int>(t))) << "time " << t;
    }
  }
  EXPECT_EQ(r.path.back(), goal[0]);
  EXPECT_EQ(r.path.size(), 6U);  // 4 moves, plus one wait for the other to clear (2, 1)
}

TEST(MapfSipp, ArrivesForGoodOnlyAfterOthersHavePassedTheGoal) {
  const Grid grid = gridFromRows({
      "......",
      "......",
  });
  const MapfGraph graph(grid);
  ReservationTable table(grid.cellCount());
  // Someone runs along the top row and crosses (2, 0) at time 3.
  const std::vector<int> other =
      test::cellIds(grid, {{5, 0}, {4, 0}, {3, 0}, {2, 0}, {1, 0}, {0, 0}});
  table.add(0, other);
  const std::vector<int> goal = test::cellIds(grid, {{2, 0}});
  const DistanceTables dist(graph, goal);
  Sipp sipp(graph);
  // The goal is one step up, but settling there before time 4 would block the runner.
  const SippResult r = sipp.plan(table, dist.table(0), grid.index({2, 1}), goal[0], 100, 1000);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.path.size(), 5U);
  EXPECT_EQ(r.path.back(), goal[0]);
  EXPECT_NE(r.path[r.path.size() - 2], goal[0]);  // no trailing wait at the goal
  for (std::size_t t = 0; t + 1 < r.path.size(); ++t) {
    EXPECT_TRUE(table.canMove(r.path[t], r.path[t + 1], static_cast<int>(t))) << "time " << t;
  }
  EXPECT_TRUE(table.canPark(goal[0], static_cast<int>(r.path.size()) - 1));
}

TEST(MapfSipp, NeverPassesAParkedAgent) {
  // The only way to the goal runs through a cell where someone has parked for good.
  const Grid grid = gridFromRows({"....."});
  const MapfGraph graph(grid);
  ReservationTable table(grid.cellCount());
  table.add(0, test::cellIds(grid, {{2, 0}}));
  const std::vector<int> goal = test::cellIds(grid, {{4, 0}});
  const DistanceTables dist(graph, goal);
  Sipp sipp(graph);
  EXPECT_FALSE(sipp.plan(table, dist.table(0), grid.index({0, 0}), goal[0], 1000, 100000).found);
}

TEST(MapfSipp, RespectsTheArrivalBound) {
  const Grid grid = gridFromRows({"......"});
  const MapfGraph graph(grid);
  const ReservationTable table(grid.cellCount());
  const std::vector<int> goal = test::cellIds(grid, {{5, 0}});
  const DistanceTables dist(graph, goal);
  Sipp sipp(graph);
  EXPECT_FALSE(sipp.plan(table, dist.table(0), grid.index({0, 0}), goal[0], 4, 1000).found);
  EXPECT_TRUE(sipp.plan(table, dist.table(0), grid.index({0, 0}), goal[0], 5, 1000).found);
  EXPECT_FALSE(sipp.plan(table, dist.table(0), grid.index({0, 0}), goal[0], 5, 2).found);
}

}  // namespace
}  // namespace corca::mapf
