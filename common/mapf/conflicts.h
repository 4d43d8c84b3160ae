// Conflict checking for classical MAPF solutions (Stern et al. 2019 definitions): vertex and swap
// conflicts, where an agent stays at the last cell of its path forever after it ends.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/map/grid.h"

namespace corca {

// paths[i][t] = cell of agent i at time t. A description of the first conflict in time (vertex
// before swap at equal time, lower agent indices first), or nullopt when there is none. An empty
// path is reported as a conflict because it gives the agent no position at all.
std::optional<std::string> findConflict(const std::vector<std::vector<Cell>>& paths);

}  // namespace corca
