// `corca bench`: compute time per agent-step of the in-process engine, single thread, planning
// excluded. Prints numbers; nothing here asserts them.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>

#include "common/engine/simulation.h"
#include "io/flags/param_flags.h"
#include "io/instance.h"
#include "tools/corca/command.h"

namespace corca::cli {
namespace {

struct BenchFlags {
  std::string map;
  std::string scen;
  std::vector<int> agents{50, 200, 1000};
  std::int64_t steps = 2000;
  int repeats = 1;
  flags::ParamFlags params;
};

long peakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

Command addBenchCommand(CLI::App& parent) {
  auto flags = std::make_shared<BenchFlags>();
  Command c;
  c.app = parent.add_subcommand("bench", "Measure compute time per agent-step (single thread)");
  c.app->add_option("--map", flags->map, "MovingAI .map file")
      ->required()
      ->check(CLI::ExistingFile);
  c.app->add_option("--scen", flags->scen, "Scenario file")->required()->check(CLI::ExistingFile);
  c.app->add_option("--agents", flags->agents, "Agent counts to measure")
      ->delimiter(',')
      ->capture_default_str();
  c.app->add_option("--steps", flags->steps, "Steps per measurement (fewer if the run ends)")
      ->capture_default_str();
  c.app->add_option("--repeats", flags->repeats, "Repeat each measurement, report the best")
      ->capture_default_str();
  flags->params.addTo(*c.app);
  c.run = [flags] {
    const Params params = flags->params.resolve();
    std::printf("%-28s %-8s %7s %7s %12s %12s %12s\n", "map", "algo", "agents", "steps",
                "us/agent-step", "ms/step", "peak_rss_MB");
    for (int n : flags->agents) {
      const io::Instance instance = io::loadInstance(flags->map, flags->scen, n, params);
      auto world = std::make_shared<const StaticWorld>(instance.grid, params);
      double best = 1e300;
      std::int64_t stepsRun = 0;
      for (int r = 0; r < std::max(1, flags->repeats); ++r) {
        Simulation sim(world, instance.scenario.agents,
                       preprocess(*world, instance.scenario.agents));
        double total = 0.0;
        while (!sim.finished() && sim.steps() < flags->steps) {
          const auto start = std::chrono::steady_clock::now();
          sim.step();
          total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        stepsRun = sim.steps();
        best = std::min(best, total);
      }
      const double perStep = best / static_cast<double>(std::max<std::int64_t>(1, stepsRun));
      std::printf("%-28s %-8s %7d %7lld %12.3f %12.4f %12.1f\n", io::baseName(flags->map).c_str(),
                  algorithmName(params.algorithm), n, static_cast<long long>(stepsRun),
                  1e6 * perStep / n, 1e3 * perStep, peakRssKb() / 1024.0);
    }
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli
