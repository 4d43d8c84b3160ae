// corca-simhost --clock wall (issue 21, item 4; docs/realtime.md): the real-time world of a
// wall-clock fleet. It plays every robot's base: takes each agent's command as it arrives,
// integrates the bodies at world_hz with an actuation delay and an acceleration limit, and
// broadcasts each robot's pose with noise that never accumulates. It referees the true bodies:
// the same RunMonitor as lock-step at every cycle boundary (arrivals, contacts, termination),
// the closest two centres at every integration step, and corridors entered from both sides.
// It never waits for an agent: a robot whose agent is late keeps its last command, and one
// whose agent is silent for the command timeout stops, as a base with a watchdog does.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/config/behaviour.h"
#include "common/engine/run_monitor.h"
#include "common/engine/simulation.h"
#include "common/random/splitmix64.h"
#include "common/realtime/loop_stats.h"
#include "dds/convert.h"
#include "dds/fleet_setup.h"
#include "dds/process_main.h"
#include "dds/ready_roster.h"
#include "dds/take.h"
#include "io/map_files.h"
#include "io/record_io.h"
#include "io/result_io.h"
#include "io/run_recorder.h"
#include "simhost/sim_host.h"

namespace corca::simhost {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

// Lead time between the start being announced and cycle 0, so that every agent has it.
constexpr double kStartLeadSeconds = 1.0;
// After the stop, how long to wait for the agents' last loop statistics.
constexpr double kFinalStatsSeconds = 1.0;

// One robot's base as the world integrates it.
struct Body {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();   // what the base does
  Vec2 commanded = Vec2::Zero();  // what it was last told, once the actuation delay has passed
  double commandTime = 0.0;       // run time of the last command
  std::deque<std::pair<double, Vec2>> pending;  // commands not yet in effect, by when they are
};

class WallWorld {
 public:
  WallWorld(const SimHostOptions& options, const std::atomic<bool>& stop)
      : options_(options), stop_(stop), participant_(busOptions()) {
    setupReader_ = participant_.reader(dds::TopicKind::kSetup, wakeup_);
    readyReader_ = participant_.reader(dds::TopicKind::kReady, wakeup_);
    statesReader_ = participant_.reader(dds::TopicKind::kStates, wakeup_);
    tickWriter_ = participant_.writer(dds::TopicKind::kTick);
    readyWriter_ = participant_.writer(dds::TopicKind::kReady);
  }

  int run() {
    const auto& flags = options_.process;
    fleet_ = dds::awaitSetup(setupReader_, wakeup_, flags.bus.domain, flags.waitSeconds, stop_);
    const Params& params = fleet_.world->params;
    if (behaviourOf(params.algorithm).fallback)
      throw std::runtime_error(std::string("--clock wall does not run the -MAPF fallback yet (") +
                               algorithmName(params.algorithm) + ")");
    agents_ = fleet_.tasks.size();
    std::vector<Vec2> goals;
    for (const AgentTask& t : fleet_.tasks) goals.push_back(t.goal);
    monitor_.emplace(fleet_.world->grid, params, goals);
    bodies_.resize(agents_);
    for (std::size_t i = 0; i < agents_; ++i) bodies_[i].position = fleet_.tasks[i].start;
    tokens_.assign(agents_, std::nullopt);
    states_.assign(agents_, AgentState{});
    if (options_.makespanFactor > 0.0) capSeconds_ = options_.makespanFactor * lockstepMakespan();

    idl::Ready ready;
    ready.first_agent(-1);
    ready.run_id(fleet_.runId);
    ready.pid(static_cast<std::int32_t>(::getpid()));
    readyWriter_->write(&ready);
    awaitProcesses();
    spdlog::info("{} agents in {} processes; wall clock x{}", agents_, blocks_.size(),
                 options_.speed);
    if (!options_.recordPath.empty()) {
      record_.emplace(options_.recordPath,
                      io::recordHeader(fleet_.mapName, fleet_.scenName, *fleet_.world, fleet_.tasks,
                                       fleet_.plan, options_.recordEvery));
    }
    return simulate();
  }

 private:
  dds::BusOptions busOptions() const {
    dds::BusOptions b = options_.process.bus;
    b.name = "corca-simhost";
    return b;
  }

  // The lock-step run of the same plan, in-process: a real-time run ends at a multiple of its
  // makespan (run time, s).
  double lockstepMakespan() const {
    Simulation sim(fleet_.world, fleet_.tasks, fleet_.plan);
    while (!sim.finished()) sim.step();
    return static_cast<double>(sim.steps()) * fleet_.world->params.dt;
  }

  void awaitProcesses() {
    const auto deadline =
        Clock::now() + std::chrono::duration<double>(options_.process.waitSeconds);
    dds::ReadyRoster roster(agents_, fleet_.runId);
    std::uint64_t seen = wakeup_.count();
    for (;;) {
      if (stop_) throw std::runtime_error("interrupted while waiting for the agents");
      for (auto& [note, info] : dds::takeAll<idl::Ready>(readyReader_))
        roster.add(note, dds::writerPrefix(info));
      if (roster.agentsComplete()) break;
      if (Clock::now() > deadline)
        throw std::runtime_error(
            membership::neverReadyText(roster.missing(), options_.process.bus.domain));
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    blocks_ = roster.blocks();
  }

  // Run time now (s): wall time since cycle 0 times the speed.
  double runNow() const {
    return options_.speed * std::chrono::duration<double>(Clock::now() - start_).count();
  }

  int simulate() {
    const Params& params = fleet_.world->params;
    const double h = 1.0 / options_.worldHz;
    const auto lead = std::chrono::duration<double>(kStartLeadSeconds);
    start_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(lead);
    startNs_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                   std::chrono::system_clock::now().time_since_epoch() + lead)
                   .count();
    const auto launched = Clock::now();
    publishFrame(0.0);  // the start: where everyone is, and when cycle 0 is
    startupSeconds_ = std::chrono::duration<double>(launched - processStart_).count();
    std::this_thread::sleep_until(start_);

    const auto framesPerCycle = 2;
    const double frameEvery = params.dt / framesPerCycle;
    double nextFrame = frameEvery / 2.0;  // half-way between cycle starts' halves
    std::int64_t cycle = 0;
    std::int64_t n = 0;
    std::string reason;
    while (!stop_) {
      const double t = static_cast<double>(n + 1) * h;
      std::this_thread::sleep_until(start_ +
                                    std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(t / options_.speed)));
      takeCommands();
      integrate(t, h);
      ++n;
      if (t + 1e-9 >= nextFrame) {
        publishFrame(t);
        nextFrame += frameEvery;
      }
      if (t + 1e-9 >= static_cast<double>(cycle + 1) * params.dt) {
        ++cycle;
        observe(cycle);
        if (monitor_->finished()) break;
        if (capSeconds_ > 0.0 && t >= capSeconds_) {
          reason = "makespan_cap";
          break;
        }
      }
    }
    if (stop_) reason = "interrupted";
    return finish(cycle, reason);
  }

  // Commands in the agents' bundles: each takes effect the actuation delay after it arrived.
  void takeCommands() {
    const double now = runNow();
    for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(statesReader_)) {
      if (auto stats = dds::loopStatsOf(bundle)) loopStats_[bundle.first_agent()] = *stats;
      for (const idl::AgentState& raw : bundle.states()) {
        if (raw.id() < 0 || static_cast<std::size_t>(raw.id()) >= agents_) continue;
        const AgentState s = dds::fromIdl(raw);
        if (!std::isfinite(s.velocity.x()) || !std::isfinite(s.velocity.y())) {
          if (badCommands_++ == 0)
            spdlog::warn("ignoring a command to agent {} that is not finite", s.id);
          continue;
        }
        auto& last = states_[static_cast<std::size_t>(s.id)];
        if (s.step < last.step) continue;  // reordered: an older cycle's command
        last = s;
        Vec2 v = s.velocity;
        const double speed = v.norm();
        if (speed > fleet_.world->params.maxSpeed) v *= fleet_.world->params.maxSpeed / speed;
        bodies_[static_cast<std::size_t>(s.id)].pending.emplace_back(now + options_.actuationDelay,
                                                                     v);
      }
      // A bundle carries every token its agents hold: those it does not carry were released.
      auto& newest = newestBundle_[bundle.first_agent()];
      if (bundle.step() < newest) continue;
      newest = bundle.step();
      for (const idl::AgentState& raw : bundle.states())
        if (raw.id() >= 0 && static_cast<std::size_t>(raw.id()) < agents_)
          tokens_[static_cast<std::size_t>(raw.id())].reset();
      for (const idl::CorridorToken& t : bundle.tokens())
        if (t.agent() >= 0 && static_cast<std::size_t>(t.agent()) < agents_)
          tokens_[static_cast<std::size_t>(t.agent())] = dds::fromIdl(t);
    }
  }

  // One integration step of every body to run time t, then the closest pair.
  void integrate(double t, double h) {
    const double most = options_.maxAcceleration * h;
    for (Body& b : bodies_) {
      while (!b.pending.empty() && b.pending.front().first <= t) {
        b.commanded = b.pending.front().second;
        b.commandTime = b.pending.front().first;
        b.pending.pop_front();
      }
      // A base stops when its agent has gone quiet (a watchdog on the command stream).
      const Vec2 goal = t - b.commandTime > options_.commandTimeout ? Vec2::Zero() : b.commanded;
      const Vec2 change = goal - b.velocity;
      const double size = change.norm();
      b.velocity = size > most ? b.velocity + change * (most / size) : goal;
      b.position += b.velocity * h;
    }
    for (std::size_t i = 0; i < agents_; ++i)
      for (std::size_t j = i + 1; j < agents_; ++j)
        minSeparation_ =
            std::min(minSeparation_, (bodies_[i].position - bodies_[j].position).norm());
  }

  // The poses every agent reads its own from (with noise that does not accumulate), the run's
  // start, and where each process listens.
  void publishFrame(double t) {
    idl::Tick tick;
    tick.step(frames_++);
    tick.stop(false);
    tick.start_ns(startNs_);
    tick.time(t);
    std::vector<float>& positions = tick.positions();
    positions.reserve(2 * agents_);
    for (std::size_t i = 0; i < agents_; ++i) {
      const Vec2 noisy = bodies_[i].position + noise();
      positions.push_back(static_cast<float>(noisy.x()));
      positions.push_back(static_cast<float>(noisy.y()));
    }
    for (const membership::HostedBlock& p : blocks_) {
      tick.process_first().push_back(p.first);
      tick.process_count().push_back(p.count);
      tick.bundles_due().push_back(0);
      tick.process_guid().insert(tick.process_guid().end(), p.host.begin(), p.host.end());
    }
    tickWriter_->write(&tick);
  }

  // Gaussian pose noise (Box-Muller on the seeded generator): the same seed, the same noise.
  Vec2 noise() {
    if (options_.poseNoise <= 0.0) return Vec2::Zero();
    const double u1 = std::max(random_.unit(), 1e-300);
    const double u2 = random_.unit();
    const double r = options_.poseNoise * std::sqrt(-2.0 * std::log(u1));
    return Vec2(r * std::cos(2.0 * M_PI * u2), r * std::sin(2.0 * M_PI * u2));
  }

  void observe(std::int64_t cycle) {
    std::vector<Vec2> positions(agents_), velocities(agents_);
    for (std::size_t i = 0; i < agents_; ++i) {
      positions[i] = bodies_[i].position;
      velocities[i] = bodies_[i].velocity;
    }
    monitor_->observe(cycle, positions, velocities);
    std::map<std::int32_t, int> inside;  // corridor -> direction bits
    for (const auto& t : tokens_)
      if (t && t->status == TokenStatus::kEntered) inside[t->corridor] |= 1 << (t->direction & 1);
    for (const auto& [corridor, bits] : inside) {
      if (bits == 3) {
        ++corridorConflicts_;
        spdlog::error("corridor {} entered from both sides", corridor);
      }
    }
    if (record_) {
      encoder_.noteContacts(*monitor_);
      if (cycle % options_.recordEvery == 0 || monitor_->finished()) {
        std::vector<io::RecordedAgent> agents(agents_);
        for (std::size_t i = 0; i < agents_; ++i)
          agents[i] = io::RecordedAgent{
              positions[i], states_[i].mode, states_[i].waypoint, tokens_[i], 0, -1};
        record_->write(encoder_.encode(cycle, agents, *monitor_, false));
      }
    }
  }

  int finish(std::int64_t cycle, const std::string& cut) {
    const std::string reason = cut.empty() ? stopReasonName(monitor_->stopReason()) : cut;
    idl::Tick tick;
    tick.step(frames_++);
    tick.stop(true);
    tick.stop_reason(reason);
    tick.start_ns(startNs_);
    tick.time(runNow());
    tickWriter_->write(&tick);
    // The agents answer the stop with their last statistics.
    const auto until = Clock::now() + std::chrono::duration<double>(kFinalStatsSeconds);
    std::uint64_t seen = wakeup_.count();
    while (Clock::now() < until) {
      for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(statesReader_))
        if (auto stats = dds::loopStatsOf(bundle)) loopStats_[bundle.first_agent()] = *stats;
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }

    proto::RunResult result =
        io::makeResult({fleet_.mapName, fleet_.scenName, "dds"}, fleet_.world->params, *monitor_);
    if (fleet_.plan.guidance.used) *result.mutable_guidance() = io::toProto(fleet_.plan.guidance);
    const double wall = static_cast<double>(cycle) * fleet_.world->params.dt / options_.speed;
    result.set_wall_s(wall);
    result.set_step_ms_mean(cycle > 0 ? 1e3 * wall / static_cast<double>(cycle) : 0.0);
    result.set_processes(static_cast<std::int32_t>(blocks_.size()));
    result.set_startup_s(startupSeconds_);
    result.set_corridor_conflicts(corridorConflicts_);
    if (!cut.empty()) {
      result.set_stop_reason(cut);
      result.set_success(false);
    }
    LoopStats total;
    for (const auto& [first, s] : loopStats_) total.merge(s);
    proto::RealtimeSummary& rt = *result.mutable_realtime();
    rt.set_speed(options_.speed);
    rt.set_cycles(total.cycles);
    rt.set_deadline_misses(total.deadlineMisses);
    rt.set_skipped(total.skipped);
    rt.set_start_lag_p50_ms(1e3 * total.startLag.quantile(0.5));
    rt.set_start_lag_p99_ms(1e3 * total.startLag.quantile(0.99));
    rt.set_start_lag_max_ms(1e3 * total.startLag.quantile(1.0));
    rt.set_state_age_p50_ms(1e3 * total.stateAge.quantile(0.5));
    rt.set_state_age_p99_ms(1e3 * total.stateAge.quantile(0.99));
    rt.set_min_separation(agents_ > 1 ? minSeparation_ : 0.0);
    rt.set_world_hz(static_cast<std::int32_t>(options_.worldHz));
    rt.set_makespan_cap_s(capSeconds_);
    const std::string line = io::toJson(result);
    std::cout << line << "\n" << std::flush;
    if (!options_.resultPath.empty()) io::writeTextFile(options_.resultPath, line + "\n");
    if (record_) record_.reset();
    const int code = stop_ ? kExitInterrupted : kExitOk;
    if (dds::canLeaveNow(options_.process.bus.transport)) dds::leaveNow(code);
    return code;
  }

  SimHostOptions options_;
  const std::atomic<bool>& stop_;
  dds::Wakeup wakeup_;
  dds::Participant participant_;
  fdds::DataReader* setupReader_ = nullptr;
  fdds::DataReader* readyReader_ = nullptr;
  fdds::DataReader* statesReader_ = nullptr;
  fdds::DataWriter* tickWriter_ = nullptr;
  fdds::DataWriter* readyWriter_ = nullptr;
  dds::Fleet fleet_;
  std::size_t agents_ = 0;
  std::vector<membership::HostedBlock> blocks_;
  std::optional<RunMonitor> monitor_;
  std::vector<Body> bodies_;
  std::vector<AgentState> states_;                     // newest from each agent
  std::vector<std::optional<CorridorToken>> tokens_;   // and its token
  std::map<std::int32_t, LoopStats> loopStats_;        // newest per process
  std::map<std::int32_t, std::int64_t> newestBundle_;  // cycle of each process's newest bundle
  std::optional<io::RecordWriter> record_;
  io::FrameEncoder encoder_;
  SplitMix64 random_{0x5eed};
  Clock::time_point processStart_ = Clock::now();
  Clock::time_point start_;
  std::int64_t startNs_ = 0;
  std::int64_t frames_ = 0;
  double startupSeconds_ = 0.0;
  double capSeconds_ = 0.0;
  double minSeparation_ = 1e9;
  std::int32_t corridorConflicts_ = 0;
  std::int64_t badCommands_ = 0;
};

}  // namespace

int runWallWorld(const SimHostOptions& options, const std::atomic<bool>& stop) {
  WallWorld world(options, stop);
  return world.run();
}

}  // namespace corca::simhost
