// The MAPF instance of a fallback group (ORCA*-MAPF, paper Related Work;
// docs/fallback-protocol.md): the grid window around the group's cells plus a margin, the local
// grid with non-members as obstacles, and each member's local goal where its own route leaves the
// window.
#pragma once

#include <optional>
#include <vector>

#include "common/map/grid.h"

namespace corca {

// Cells [lo, hi] (inclusive) of the map; the instance grid is this grown by one ring, so that the
// first route cell outside the window is still a cell of the instance.
struct FallbackWindow {
  Cell lo, hi;
  bool contains(Cell c) const { return c.x >= lo.x && c.y >= lo.y && c.x <= hi.x && c.y <= hi.y; }
};

// The bounding box of `cells` grown by `margin` cells on every side, clipped to the map.
FallbackWindow windowAround(const Grid& map, const std::vector<Cell>& cells, int margin);

// The instance grid: the window plus one ring, clipped to the map. `origin` is the map cell of
// local cell (0, 0); blocked are the map's blocked cells and the given obstacle cells.
struct WindowGrid {
  Grid grid;
  Cell origin;
  Cell toLocal(Cell c) const { return Cell{c.x - origin.x, c.y - origin.y}; }
  Cell toMap(Cell c) const { return Cell{c.x + origin.x, c.y + origin.y}; }
};
WindowGrid windowGrid(const Grid& map, const FallbackWindow& window,
                      const std::vector<Cell>& obstacles);

// The first cell of the route (the polyline from `position` through `route`) outside the
// window, or the cell of the route's last point when the whole route stays inside.
Cell routeExit(const Grid& map, const FallbackWindow& window, const Vec2& position,
               const std::vector<Vec2>& route);

// Distinct local goals, in map cells, for members wanting `desired` (one per member) and starting
// at `starts` (instance cells). Members are served in `order`; one whose cell is blocked in the
// instance, already taken, or cut off from its start by obstacles gets the nearest free untaken
// cell it can reach (breadth first from its desired cell over the whole instance). nullopt when
// none is left.
std::optional<std::vector<Cell>> distinctGoals(const WindowGrid& instance,
                                               const std::vector<Cell>& desired,
                                               const std::vector<Cell>& starts,
                                               const std::vector<int>& order);

}  // namespace corca
