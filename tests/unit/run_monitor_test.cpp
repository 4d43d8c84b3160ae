// RunMonitor::agentsInContact: which agents a replay marks, from the same contacts the collision
// counts are made of.
#include "common/engine/run_monitor.h"

#include <gtest/gtest.h>

#include "common/config/params.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

TEST(RunMonitor, AgentsInContactWithEachOtherOrAWall) {
  const Grid grid = test::gridFromRows({
      "........",
      "........",
      "...@....",
      "........",
  });
  const Params params;  // radius 0.3
  const std::vector<Vec2> goals(5, Vec2(7.5, 3.5));
  RunMonitor monitor(grid, params, goals);
  const std::vector<Vec2> velocities(5, Vec2::Zero());
  // 0 and 1 overlap; 2 touches the blocked cell (3, 2) from the left; 3 and 4 are clear.
  monitor.observe(1,
                  {Vec2(0.5, 0.5), Vec2(0.9, 0.5), Vec2(2.8, 2.5), Vec2(6.5, 0.5), Vec2(5.5, 3.5)},
                  velocities);
  EXPECT_EQ(monitor.agentsInContact(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(monitor.agentCollisions(), 1);
  EXPECT_EQ(monitor.obstacleCollisions(), 1);

  monitor.observe(2,
                  {Vec2(0.5, 0.5), Vec2(1.5, 0.5), Vec2(2.5, 3.5), Vec2(6.5, 0.5), Vec2(5.5, 3.5)},
                  velocities);
  EXPECT_TRUE(monitor.agentsInContact().empty());
}

}  // namespace
}  // namespace corca
