// Flags for every run parameter (common/config/params.h). Precedence: defaults, then the
// --config file, then flags given on the command line.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common/config/params.h"

namespace corca::cli {

class ParamFlags {
 public:
  void addTo(CLI::App& app);
  // Throws InputError on a bad value (named by its flag) or a bad config file.
  Params resolve() const;
  bool algorithmGiven() const { return algo_.has_value(); }

 private:
  std::string configPath_;
  std::optional<std::string> algo_;
  std::optional<double> radius_, safetyMargin_, maxSpeed_, dt_, observationRange_, timeHorizon_,
      timeHorizonObst_, obstacleRange_, goalTolerance_, waypointTolerance_, stallSpeed_, cellSize_,
      corridorApproach_, driftAlpha_, expansionReach_, corridorBatchLimit_, mapfStallSpeed_;
  std::optional<int> maxNeighbours_, stallWindow_, mapfStallWindow_;
  std::optional<std::int64_t> maxSteps_;
  std::optional<std::uint32_t> seed_;
};

}  // namespace corca::cli
