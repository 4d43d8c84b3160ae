// The preferred velocity towards a point, which the agent's modes share.
#pragma once

#include <algorithm>

#include "common/config/params.h"
#include "common/geometry/vec2.h"

namespace corca {

// At full speed from `position` towards `target`; with `stopThere`, slow enough near it that the
// step lands on the target instead of overshooting it. Zero at the target.
inline Vec2 towards(const Params& params, const Vec2& position, const Vec2& target,
                    bool stopThere) {
  const Vec2 delta = target - position;
  const double dist = delta.norm();
  if (dist <= 0.0) return Vec2::Zero();
  const double speed = stopThere ? std::min(params.maxSpeed, dist / params.dt) : params.maxSpeed;
  return delta * (speed / dist);
}

}  // namespace corca
