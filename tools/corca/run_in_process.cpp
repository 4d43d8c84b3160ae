#include "tools/corca/run_in_process.h"

#include <time.h>

#include <chrono>
#include <optional>

#include "common/engine/simulation.h"
#include "common/faults/fault_parse.h"
#include "io/output_file.h"
#include "io/plan_io.h"
#include "io/record_io.h"
#include "io/result_io.h"
#include "io/run_recorder.h"

namespace corca::cli {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the calling thread: what a step cost, whatever else shares the core.
double threadCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<io::RecordedAgent> recordedAgents(const Simulation& sim) {
  std::vector<io::RecordedAgent> agents(sim.agentCount());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Decision& d = sim.lastDecisions()[i];
    agents[i] = io::RecordedAgent{
        sim.positions()[i], d.mode, d.waypoint, d.token, static_cast<std::uint8_t>(d.fallbackPhase),
        d.fallbackGroup};
  }
  return agents;
}

// Wall clock around every -MAPF solve: the core itself never reads a clock.
class SolveTimer : public SolveObserver {
 public:
  void solveStarted(std::size_t) override { start_ = Clock::now(); }
  void solveFinished(std::size_t) override { seconds_ += secondsSince(start_); }
  double seconds() const { return seconds_; }

 private:
  Clock::time_point start_;
  double seconds_ = 0.0;
};

}  // namespace

proto::RunResult runInProcess(const io::Instance& instance, const Params& params,
                              const RunOptions& options) {
  const auto planStart = Clock::now();
  auto world = std::make_shared<const StaticWorld>(instance.grid, params);
  const FleetPlan plan =
      io::planInstance(*world, instance, options.plan ? &*options.plan : nullptr);
  Simulation sim(world, instance.scenario.agents, plan);
  sim.setFaults(options.faults);
  const double planSeconds = secondsSince(planStart);
  const bool fallback = behaviourOf(params.algorithm).fallback;
  SolveTimer solveTimer;
  sim.setSolveObserver(&solveTimer);

  // Written beside the target and renamed once complete: a failed run leaves no half record.
  std::optional<io::OutputFile> recordFile;
  std::optional<io::RecordWriter> record;
  io::FrameEncoder encoder;
  if (!options.recordPath.empty()) {
    recordFile.emplace(options.recordPath);
    record.emplace(recordFile->tempPath(),
                   io::recordHeader(io::baseName(instance.mapPath), io::baseName(instance.scenPath),
                                    *world, instance.scenario.agents, plan, options.recordEvery),
                   options.recordPath);
    record->write(encoder.encode(sim.steps(), recordedAgents(sim), sim.monitor(), fallback));
  }

  double wall = 0.0;
  double cpu = 0.0;
  double stepMax = 0.0;
  while (!sim.finished()) {
    const auto stepStart = Clock::now();
    const double cpuStart = threadCpuSeconds();
    sim.step();
    cpu += threadCpuSeconds() - cpuStart;
    const double seconds = secondsSince(stepStart);
    wall += seconds;
    stepMax = std::max(stepMax, seconds);
    if (record) encoder.noteContacts(sim.monitor());
    if (record && (sim.steps() % options.recordEvery == 0 || sim.finished()))
      record->write(encoder.encode(sim.steps(), recordedAgents(sim), sim.monitor(), fallback));
  }
  if (record) {
    record->finish();
    recordFile->commit();
  }

  proto::RunResult result =
      io::makeResult({io::baseName(instance.mapPath), io::baseName(instance.scenPath), "inprocess"},
                     params, sim.monitor());
  result.set_plan_s(planSeconds);
  if (!options.faults.none()) result.set_fault(faults::describe(options.faults));
  if (plan.guidance.used) {
    *result.mutable_guidance() = io::toProto(plan.guidance);
  }
  result.set_wall_s(wall);
  result.set_step_ms_mean(sim.steps() > 0 ? 1e3 * wall / static_cast<double>(sim.steps()) : 0.0);
  result.set_step_ms_max(1e3 * stepMax);
  result.set_step_cpu_ms_mean(sim.steps() > 0 ? 1e3 * cpu / static_cast<double>(sim.steps()) : 0.0);
  if (fallback) {
    const FallbackStats fb = sim.fallbackStats();
    result.set_mapf_calls(static_cast<std::int32_t>(fb.calls));
    result.set_mapf_agents(static_cast<std::int32_t>(fb.agents));
    result.set_mapf_solve_ms(1e3 * solveTimer.seconds());
    result.set_mapf_failed(static_cast<std::int32_t>(fb.failed));
  }
  return result;
}

}  // namespace corca::cli
