// Drift mode (paper, Algorithm 5): the preferred velocity of an agent that waits for a corridor.
#pragma once

#include "common/policy/neighbourhood.h"

namespace corca {

// Give way to the neighbourhood, or ease back towards `origin`, where the wait began.
Vec2 driftVelocity(const Neighbourhood& around, const Vec2& origin);

}  // namespace corca
