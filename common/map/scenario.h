// Agent tasks of an instance: continuous starts and goals in metres (see grid.h for the frame).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geometry/vec2.h"

namespace corca {

struct AgentTask {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  int sourceLine = 0;  // line of the scenario file it came from, for error messages
  // corca's own scenario format only (issue 21 item 3): this robot's true radius (m) and maximum
  // speed (m/s) where they are not the run's parameters; MovingAI scenarios leave them unset.
  std::optional<double> radius = std::nullopt;
  std::optional<double> maxSpeed = std::nullopt;
};

struct Scenario {
  std::string source;   // file name used in error messages
  std::string mapName;  // as written in the scenario (file name, no directory)
  int mapWidth = 0;
  int mapHeight = 0;
  std::vector<AgentTask> agents;
};

}  // namespace corca
