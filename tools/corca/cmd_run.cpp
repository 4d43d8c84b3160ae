// `corca run`: one instance, in-process, result as JSON or a short summary.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "io/flags/instance_flags.h"
#include "io/flags/output_flags.h"
#include "io/flags/param_flags.h"
#include "io/map_files.h"
#include "io/plan_io.h"
#include "io/result_io.h"
#include "tools/corca/command.h"
#include "tools/corca/render.h"
#include "tools/corca/run_in_process.h"

namespace corca::cli {
namespace {

struct RunFlags {
  flags::InstanceFlags instance;
  bool json = false;
  std::string record;
  int recordEvery = 1;
  std::string picture;
  std::string resultPath;
  std::string plan;
  flags::ParamFlags params;
};

void printSummary(const proto::RunResult& r) {
  std::printf("%s on %s (%s), %d agents: %s after %d steps (%s)\n", r.algo().c_str(),
              r.map().c_str(), r.scen().c_str(), r.agents(), r.success() ? "SOLVED" : "NOT SOLVED",
              r.steps(), r.stop_reason().c_str());
  std::printf("  arrived %d/%d  flowtime %.1f s%s  makespan %.1f s\n", r.arrived(), r.agents(),
              r.flowtime(), r.flowtime_partial() ? " (arrived agents only)" : "", r.makespan());
  std::printf("  collisions: agent-agent %d, agent-obstacle %d\n", r.collisions_agent(),
              r.collisions_obstacle());
  std::printf("  planning %.3f s, stepping %.3f s (%.3f ms/step mean, %.3f max)\n", r.plan_s(),
              r.wall_s(), r.step_ms_mean(), r.step_ms_max());
}

}  // namespace

Command addRunCommand(CLI::App& parent) {
  auto flags = std::make_shared<RunFlags>();
  Command c;
  c.app = parent.add_subcommand("run", "Run one instance in-process and print its result");
  flags->instance.addTo(*c.app);
  c.app->add_flag("--json", flags->json, "Print the result as one JSON line");
  c.app->add_option("--record", flags->record,
                    "Write the run record (length-delimited Protobuf) here");
  c.app->add_option("--record-every", flags->recordEvery, "Record one frame every K steps (1)")
      ->check(flags::kPositiveInteger);
  c.app->add_option("--picture", flags->picture, "Draw the run (.png or .svg) from its record");
  c.app->add_option("--result", flags->resultPath, "Also write the result JSON to this file");
  c.app
      ->add_option("--plan", flags->plan,
                   "Use this `corca plan` file instead of planning now (its --algo unless given)")
      ->check(CLI::ExistingFile);
  flags->params.addTo(*c.app);
  flags->params.addFaultTo(*c.app);
  c.run = [flags] {
    // Outputs first: a typo in one must not cost a whole run.
    flags::checkPicturePath({"--picture", flags->picture});
    flags::checkOutputs(
        {{"--record", flags->record},
         {"--picture", flags->picture},
         {"--result", flags->resultPath}},
        {flags->instance.map, flags->instance.scen, flags->params.configPath(), flags->plan});
    Params params = flags->params.resolve();
    RunOptions options;
    options.faults = flags->params.faultSpec();
    if (!flags->plan.empty()) {
      options.plan = io::SavedPlan{flags->plan, io::readPlanFile(flags->plan)};
      const auto algo = parseAlgorithm(options.plan->file.config().algo());
      if (algo && !flags->params.algorithmGiven()) params.algorithm = *algo;
    }
    const io::Instance instance = flags->instance.load(params);
    options.recordPath = flags->record;
    options.recordEvery = flags->recordEvery;
    std::string scratchRecord;
    if (!flags->picture.empty() && options.recordPath.empty()) {
      scratchRecord = (std::filesystem::temp_directory_path() /
                       ("corca-" + std::to_string(::getpid()) + ".rec"))
                          .string();
      options.recordPath = scratchRecord;
    }
    const proto::RunResult result = runInProcess(instance, params, options);
    if (!flags->picture.empty()) {
      renderRecord(options.recordPath, flags->picture, RenderOptions{});
      if (!scratchRecord.empty()) std::filesystem::remove(scratchRecord);
    }
    if (!flags->resultPath.empty()) io::writeTextFile(flags->resultPath, io::toJson(result) + "\n");
    if (flags->json) {
      std::cout << io::toJson(result) << std::endl;
    } else {
      printSummary(result);
      if (!flags->record.empty()) std::printf("  record: %s\n", flags->record.c_str());
      if (!flags->picture.empty()) std::printf("  picture: %s\n", flags->picture.c_str());
    }
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli
