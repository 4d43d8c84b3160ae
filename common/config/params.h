// Every tunable of a run, with the paper's settings as defaults (Experiment section,
// Benchmarking). The io layer fills it from flags or a config file and echoes it into results;
// each field's config name, range, unit and meaning are in param_table.h, its one row there.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace corca {

enum class Algorithm { kOrca, kOrcaMapf, kCorca, kCorcaMapf, kLnsOrca, kCorcaNoDrift };

const char* algorithmName(Algorithm a);
std::optional<Algorithm> parseAlgorithm(const std::string& name);
// Every algorithm's name, comma-separated, in the order of the enum.
std::string algorithmNames();

// The agent-obstacle ORCA horizon an algorithm runs with unless told otherwise. ORCA* and
// ORCA*-MAPF keep the public baseline's 33 s. The guidance-following family (C-ORCA* and its
// variants, LNS-ORCA* included so the ablation isolates dependencies and drift) uses 5 s: its
// string-pulled legs graze corners at exactly radius plus margin by construction, and with a
// 33 s horizon the two corners of a one-cell gap leave an agent that arrives off-centre almost
// no velocity that enters (docs/benchmarks.md, the wall horizon section).
double defaultWallHorizon(Algorithm a);

// How agents agree on corridors (docs/corridor-tokens.md): the step rule, which needs every token
// of step k seen at step k+1 and takes silence for release, or the delay-proof handshake.
enum class TokenProtocol { kStep, kHandshake };

const char* tokenProtocolName(TokenProtocol t);
std::optional<TokenProtocol> parseTokenProtocol(const std::string& name);
// Every token protocol's name, comma-separated, in the order of the enum.
std::string tokenProtocolNames();

struct Params {
  Algorithm algorithm = Algorithm::kOrca;

  // Agent body and kinematics.
  double radius = 0.3;        // true radius: collisions are judged with it
  double safetyMargin = 0.1;  // added to the radius when velocities are computed
  double maxSpeed = 1.0;      // m/s
  double dt = 0.1;            // s per step (10 steps per simulated second)

  // ORCA.
  double observationRange = 3.0;  // neighbours farther than this are not seen
  int maxNeighbours = 10;         // nearest first, ties broken by id
  double timeHorizon = 5.4;       // s, agent-agent
  // s, agent-obstacle; unset means the algorithm's default, wallHorizon().
  std::optional<double> timeHorizonObst;
  double obstacleRange = 1.0;  // m from the agent's centre; segments farther are ignored

  // Goals and waypoints.
  double goalTolerance = 0.1;      // an agent within this of its goal is parked there
  double waypointTolerance = 0.3;  // an intermediate waypoint within this is popped

  // C-ORCA* execution (paper, ORCA*-Execution).
  double corridorApproach = 1.5;     // m from the first corridor cell's centre at which to claim it
  double driftAlpha = 0.5;           // drift speed factor back to the drift origin, in (0, 1)
  double expansionReach = 1.0;       // m; near a waiting agent counts as approaching its corridor
  double corridorBatchLimit = 10.0;  // s an opposite claim may wait while a stream keeps joining

  // -MAPF fallback (paper, Experiment: triggered after 250 steps without moving). An agent not
  // at its goal whose mean speed over the window stays below the speed, next to a stalled
  // neighbour, starts a group (docs/fallback-protocol.md).
  int mapfStallWindow = 250;    // steps
  double mapfStallSpeed = 0.1;  // m/s

  // Termination (Experiment section): success when all parked; failure on stall or step limit.
  std::int64_t maxSteps = 30000;
  int stallWindow = 1000;    // steps
  double stallSpeed = 1e-4;  // mean speed over the window below this = stalled

  // Map scaling: metres per grid cell.
  double cellSize = 1.0;

  std::uint32_t seed = 1;

  // The corridor-token protocol; unset means the clock's: the step rule in lock-step runs, the
  // handshake on the wall clock (tokenProtocolOr).
  std::optional<TokenProtocol> tokenProtocol;

  double velocityRadius() const { return radius + safetyMargin; }
  // The corridor batch limit in steps: how long an opposite claim may wait while a stream joins,
  // and how long an agent back out of its goal's corridor defers its claim.
  std::int64_t corridorBatchLimitSteps() const {
    return static_cast<std::int64_t>(corridorBatchLimit / dt);
  }
  TokenProtocol tokenProtocolOr(TokenProtocol clockDefault) const {
    return tokenProtocol.value_or(clockDefault);
  }
  double wallHorizon() const { return timeHorizonObst.value_or(defaultWallHorizon(algorithm)); }
};

// First violated rule as "field: reason", or nullopt when every value is usable: each field's
// range (param_table.h), then that radius plus margin leaves one-cell passages open.
std::optional<std::string> checkParams(const Params& p);

}  // namespace corca
