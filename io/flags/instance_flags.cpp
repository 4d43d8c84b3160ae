#include "io/flags/instance_flags.h"

#include "io/flags/usage.h"

namespace corca::flags {

void InstanceFlags::addTo(CLI::App& app) {
  app.add_option("--map", map, "MovingAI .map file")->required()->check(CLI::ExistingFile);
  app.add_option("--scen", scen, "MovingAI .scen or corca .scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--agents", agents, "Number of agents: the first N of the scenario")
      ->required()
      ->check(kPositiveInteger);
}

}  // namespace corca::flags
