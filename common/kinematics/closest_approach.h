// Continuous-time contact geometry for the real-time world's referee (issue 21, item 4): between
// two integration steps every centre moves along a straight segment, so contacts at the true
// radius are found where two discs, or a disc and a blocked cell, come closest within the step,
// not only at the step's ends.
#pragma once

#include <optional>
#include <vector>

#include "common/geometry/vec2.h"
#include "common/map/grid.h"

namespace corca {

struct Approach {
  double distance = 0.0;  // the least distance between the centres
  double time = 0.0;      // when, from the interval's start, in [0, span]
};

// Two centres moving linearly over an interval of `span` s, from a0 to a1 and from b0 to b1:
// when they are closest and how close (the earliest moment when they keep a constant distance).
Approach closestApproach(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1,
                         double span);

// The first moment in [0, span] at which the centres are closer than `reach` (the sum of the
// radii), or nullopt when they never are. Touching exactly is no contact.
std::optional<double> firstCloserThan(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                      const Vec2& b1, double span, double reach);

// The blocked cells a disc of `radius` overlaps while its centre moves in a straight line from
// p0 to p1, in row-major order; cells off the map count as blocked and are listed with their
// out-of-range coordinates. Touching exactly is no contact.
std::vector<Cell> blockedCellsSwept(const Grid& grid, const Vec2& p0, const Vec2& p1,
                                    double radius);

}  // namespace corca
