// `corca gen-gap`: the paper's Gap instances as MovingAI .scen files, one file per instance;
// an instance of k agents takes the first k lines, which keeps the odd agent on the left.
#include <cstdio>
#include <filesystem>

#include "common/map/gap_instances.h"
#include "io/instance.h"
#include "io/map_files.h"
#include "tools/corca/command.h"

namespace corca::cli {
namespace {

struct GenGapFlags {
  std::string map = "data/maps/gap-64-64.map";
  int agents = 250;
  int instances = 25;
  std::uint32_t seed = 1;
  std::string outDir = "data/scens/gap";
};

}  // namespace

Command addGenGapCommand(CLI::App& parent) {
  auto flags = std::make_shared<GenGapFlags>();
  Command c;
  c.app = parent.add_subcommand(
      "gen-gap", "Generate Gap instances (agents split across the wall, goals opposite)");
  c.app->add_option("--map", flags->map, "Gap map (a wall column with one opening)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  c.app->add_option("--agents", flags->agents, "Agents per instance file")
      ->check(flags::kPositiveInteger)
      ->capture_default_str();
  c.app->add_option("--instances", flags->instances, "Number of instance files")
      ->check(flags::kPositiveInteger)
      ->capture_default_str();
  c.app->add_option("--seed", flags->seed, "Instance i uses seed + i - 1")->capture_default_str();
  c.app->add_option("--out-dir", flags->outDir, "Directory for <map>-<i>.scen")
      ->capture_default_str();
  c.run = [flags] {
    const Grid grid = io::loadMapFile(flags->map, 1.0);
    const std::string mapName = io::baseName(flags->map);
    const std::string stem = mapName.substr(0, mapName.rfind('.'));
    std::filesystem::create_directories(flags->outDir);
    for (int i = 1; i <= flags->instances; ++i) {
      const Scenario scen = generateGapScenario(
          grid, flags->agents, flags->seed + static_cast<std::uint32_t>(i) - 1, mapName);
      const std::string path = flags->outDir + "/" + stem + "-" + std::to_string(i) + ".scen";
      io::writeTextFile(path, formatMovingAiScen(scen, grid));
      std::printf("wrote %s (%d agents)\n", path.c_str(), flags->agents);
    }
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli
