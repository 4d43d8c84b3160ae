// `corca plan`: pre-processing only (paper, Algorithm 2), written as a Protobuf PlanFile for
// `corca run --plan` and, later, the coordinator.
#include <chrono>
#include <cstdio>

#include "io/flags/instance_flags.h"
#include "io/flags/output_flags.h"
#include "io/flags/param_flags.h"
#include "io/instance.h"
#include "io/plan_io.h"
#include "tools/corca/command.h"

namespace corca::cli {
namespace {

struct PlanFlags {
  flags::InstanceFlags instance;
  std::string out;
  flags::ParamFlags params;
};

}  // namespace

Command addPlanCommand(CLI::App& parent) {
  auto flags = std::make_shared<PlanFlags>();
  Command c;
  c.app = parent.add_subcommand(
      "plan", "Pre-process an instance (guidance, corridors, waypoints) into a plan file");
  flags->instance.addTo(*c.app);
  c.app->add_option("-o,--output", flags->out, "Plan file to write (binary corca.proto.PlanFile)")
      ->required();
  flags->params.addTo(*c.app);
  c.run = [flags] {
    flags::checkOutputs({{"-o", flags->out}},
                        {flags->instance.map, flags->instance.scen, flags->params.configPath()});
    const Params params = flags->params.resolve();
    const io::Instance instance = flags->instance.load(params);
    const auto start = std::chrono::steady_clock::now();
    const FleetPlan plan = preprocess(StaticWorld(instance.grid, params), instance.scenario.agents);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::writePlanFile(
        flags->out,
        io::toPlanFile(plan, params, instance.grid, instance.scenario.agents,
                       io::baseName(instance.mapPath), io::baseName(instance.scenPath)));
    std::printf("wrote %s: %zu agents, %s, planned in %.3f s", flags->out.c_str(),
                plan.agents.size(), algorithmName(params.algorithm), seconds);
    if (plan.guidance.used) {
      std::printf(", guidance %s, sum of costs %lld (individual shortest %lld)",
                  plan.guidance.solved ? "solved" : ("FAILED: " + plan.guidance.failure).c_str(),
                  static_cast<long long>(plan.guidance.sumOfCosts),
                  static_cast<long long>(plan.guidance.sumOfShortest));
    }
    std::printf("\n");
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli
