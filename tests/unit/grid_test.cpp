// The coordinate convention of common/map/grid.h: which cell holds a point.
#include "common/map/grid.h"

#include <gtest/gtest.h>

#include <vector>

namespace corca {
namespace {

TEST(Grid, CellAtFloorsBothCoordinatesIncludingNegativeOnes) {
  const Grid grid(4, 3, std::vector<std::uint8_t>(12, 0));
  EXPECT_EQ(grid.cellAt(Vec2(0.0, 0.0)), (Cell{0, 0}));
  EXPECT_EQ(grid.cellAt(Vec2(3.999, 2.5)), (Cell{3, 2}));
  EXPECT_EQ(grid.cellAt(Vec2(2.0, 1.0)), (Cell{2, 1}));  // a cell owns its lower edges
  EXPECT_EQ(grid.cellAt(Vec2(-0.5, 1.5)), (Cell{-1, 1}));
  EXPECT_EQ(grid.cellAt(Vec2(-1.0, -2.0)), (Cell{-1, -2}));
  EXPECT_EQ(grid.cellAt(Vec2(-1e-9, 4.2)), (Cell{-1, 4}));
}

TEST(Grid, CellAtScalesByTheCellSize) {
  const Grid grid(4, 4, std::vector<std::uint8_t>(16, 0), 0.5);
  EXPECT_EQ(grid.cellAt(Vec2(1.2, 0.49)), (Cell{2, 0}));
  EXPECT_EQ(grid.cellAt(Vec2(-0.2, 1.5)), (Cell{-1, 3}));
  EXPECT_EQ(grid.cellAt(grid.centre(Cell{3, 1})), (Cell{3, 1}));
}

}  // namespace
}  // namespace corca
