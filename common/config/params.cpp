#include "common/config/params.h"

#include <array>
#include <utility>

#include "common/config/param_table.h"

namespace corca {
namespace {

constexpr std::array<std::pair<Algorithm, const char*>, 6> kAlgorithmNames = {{
    {Algorithm::kOrca, "orca"},
    {Algorithm::kOrcaMapf, "orca-mapf"},
    {Algorithm::kCorca, "corca"},
    {Algorithm::kCorcaMapf, "corca-mapf"},
    {Algorithm::kLnsOrca, "lns-orca"},
    {Algorithm::kCorcaNoDrift, "corca-nodrift"},
}};

constexpr std::array<std::pair<TokenProtocol, const char*>, 2> kTokenProtocolNames = {{
    {TokenProtocol::kStep, "step"},
    {TokenProtocol::kHandshake, "handshake"},
}};

}  // namespace

const char* tokenProtocolName(TokenProtocol t) {
  for (const auto& [protocol, name] : kTokenProtocolNames)
    if (protocol == t) return name;
  return "unknown";
}

std::optional<TokenProtocol> parseTokenProtocol(const std::string& name) {
  for (const auto& [protocol, n] : kTokenProtocolNames)
    if (name == n) return protocol;
  return std::nullopt;
}

std::string tokenProtocolNames() {
  std::string names;
  for (const auto& [protocol, name] : kTokenProtocolNames)
    names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

const char* algorithmName(Algorithm a) {
  for (const auto& [algo, name] : kAlgorithmNames)
    if (algo == a) return name;
  return "unknown";
}

std::optional<Algorithm> parseAlgorithm(const std::string& name) {
  for (const auto& [algo, n] : kAlgorithmNames)
    if (name == n) return algo;
  return std::nullopt;
}

double defaultWallHorizon(Algorithm a) {
  constexpr double kBaselineWallHorizon = 33.0;
  constexpr double kGuidedWallHorizon = 5.0;
  return a == Algorithm::kOrca || a == Algorithm::kOrcaMapf ? kBaselineWallHorizon
                                                            : kGuidedWallHorizon;
}

std::string algorithmNames() {
  std::string names;
  for (const auto& [algo, name] : kAlgorithmNames)
    names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

std::optional<std::string> checkParams(const Params& p) {
  for (const ParamInfo& info : paramTable())
    if (auto problem = checkParam(p, info)) return problem;
  if (2.0 * p.velocityRadius() >= p.cellSize)
    return "safety_margin: radius plus safety margin must be below half the cell size, or one-cell "
           "passages close";
  // An agent a cell from its goal must not count as arrived (nor every agent at the first step).
  if (p.goalTolerance > 0.5 * p.cellSize)
    return "goal_tolerance: must be at most half the cell size";
  return std::nullopt;
}

}  // namespace corca
