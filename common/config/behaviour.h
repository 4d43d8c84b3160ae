// Which parts of C-ORCA* an algorithm switches on (paper, C-ORCA* section and the ablations).
#pragma once

#include "common/config/params.h"

namespace corca {

struct Behaviour {
  bool guidance = false;      // waypoints from MAPF guidance paths instead of Theta*
  bool losRepair = false;     // GetWaypoint: replan when the waypoint is out of sight
  bool yieldAtGoal = false;   // GetWaypoint: leave a goal that is a neighbour's waypoint
  bool dependencies = false;  // CheckDependency with corridor tokens
  bool drift = false;         // waiting agents drift (else they hold still)
  bool fallback = false;      // the -MAPF fallback for deadlocks (docs/fallback-protocol.md)
};

inline Behaviour behaviourOf(Algorithm a) {
  switch (a) {
    case Algorithm::kOrca:
      return Behaviour{};
    case Algorithm::kOrcaMapf:
      return Behaviour{false, false, false, false, false, true};
    case Algorithm::kLnsOrca:
      return Behaviour{true, false, false, false, false};
    case Algorithm::kCorcaNoDrift:
      return Behaviour{true, true, true, true, false};
    case Algorithm::kCorca:
      return Behaviour{true, true, true, true, true};
    case Algorithm::kCorcaMapf:
      return Behaviour{true, true, true, true, true, true};
  }
  return Behaviour{};
}

}  // namespace corca
