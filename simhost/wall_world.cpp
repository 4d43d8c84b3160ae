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
#include <array>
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
#include "common/kinematics/base_body.h"
#include "common/kinematics/closest_approach.h"
#include "common/kinematics/pose_noise.h"
#include "common/membership/id_list.h"
#include "common/membership/verdicts.h"
#include "common/membership/wall_membership.h"
#include "common/realtime/loop_stats.h"
#include "common/robot/ros_names.h"
#include "dds/base_link.h"
#include "dds/convert.h"
#include "dds/fleet_setup.h"
#include "dds/peer_events.h"
#include "dds/process_main.h"
#include "dds/ready_roster.h"
#include "dds/robot_link.h"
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

// One robot's base as the world plays it: the true body, and when its agent last spoke.
struct Body {
  BaseBody base;
  double lastCommand = 0.0;  // run time of the last command's arrival
  bool stopped = false;      // by the watchdog, until the next command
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
    peers_.listen(participant_, [this] { return wallNow(); });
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
    // Robots of different sizes and speeds: contacts at the sum of their true radii, and each
    // base held to its own speed limit (the plan's bodies).
    uniform_ = uniformBodies(fleet_.plan.bodies, params);
    if (!uniform_) monitor_->useRadii(radiiOf(fleet_.plan.bodies));
    BaseLimits limits;
    limits.maxSpeed = params.maxSpeed;
    limits.maxAccel = options_.maxAcceleration;
    for (std::size_t i = 0; i < agents_; ++i) {
      limits.maxSpeed = bodyAt(fleet_.plan.bodies, i, params).maxSpeed;
      bodies_.push_back(Body{BaseBody(*parseBaseKind(options_.base), limits,
                                      options_.actuationDelay, Pose2{fleet_.tasks[i].start, 0.0}),
                             0.0, false});
      previous_.push_back(fleet_.tasks[i].start);
      dds::RobotInterfaceOptions link =
          dds::interfaceOf(options_.robot, static_cast<std::int32_t>(i));
      const bool external = std::find(options_.externalBases.begin(), options_.externalBases.end(),
                                      static_cast<std::int32_t>(i)) != options_.externalBases.end();
      spdlog::info("world: agent {}'s base ({}): {}", i,
                   external ? "played outside" : "played here", dds::describeInterface(link));
      if (external) {
        // Odometry of an outside base begins at its start; a map pose needs no origin.
        const Vec2& start = fleet_.tasks[i].start;
        if (link.pose_source == dds::PoseSource::kOdometry)
          link.odom_to_map = robot::FrameMap{{start.x(), start.y(), 0.0}};
        watched_.push_back(
            std::make_unique<dds::RobotLink>(participant_.domainParticipant(), link));
        bases_.push_back(nullptr);
      } else {
        watched_.push_back(nullptr);
        bases_.push_back(std::make_unique<dds::BaseLink>(participant_.domainParticipant(), link));
      }
    }
    for (std::int32_t id : options_.externalBases)
      if (static_cast<std::size_t>(id) >= agents_)
        throw std::runtime_error("--external-bases: agent " + std::to_string(id) +
                                 " is not in the plan (" + std::to_string(agents_) + " agents)");
    tokens_.assign(agents_, std::nullopt);
    handshakes_.assign(agents_, {});
    states_.assign(agents_, AgentState{});
    externalPose_.assign(agents_, std::nullopt);
    noise_.positionSigma = options_.poseNoise;
    noise_.headingSigma = options_.poseNoise;
    noise_.seed = params.seed;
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
    blocks_ =
        dds::awaitAgents(readyReader_, wakeup_, agents_, fleet_.runId, options_.process, stop_);
    // As in lock-step: a process whose lease ran out, gone half a lease more, is lost. By then
    // its robot has stopped: the command watchdog is shorter than the lease.
    membership_.emplace(blocks_, options_.process.bus.leaseSeconds / 2.0);
  }

  // Wall seconds since the world started: the clock of the leases.
  double wallNow() const {
    return std::chrono::duration<double>(Clock::now() - processStart_).count();
  }

  // Discovery's news of the agent processes, and the losses it makes
  // (membership/wall_membership.h). Returns the verdict that ends the run, if any: a loss without
  // --tolerate-loss.
  std::optional<membership::Verdict> checkLosses() {
    peers_.feed(*membership_);
    const std::vector<std::int32_t> fresh = membership_->poll(wallNow());
    if (fresh.empty()) return std::nullopt;
    spdlog::warn("lost {} (no news for {} s)", membership::idList(fresh),
                 options_.process.bus.leaseSeconds);
    if (!options_.tolerateLoss) return membership::lostVerdict(fresh, membership_->lost());
    nextTick_ = 0.0;  // the next frame tells the agents, without waiting for the second
    return std::nullopt;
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
      // A world that falls behind its own clock applies commands late: say by how much.
      worldLag_ = std::max(worldLag_, runNow() - t);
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
        if ((verdict_ = checkLosses())) break;
        if (membership_->onlyLostRemain(monitor_->atGoal())) {
          verdict_ = membership::arrivedExceptLostVerdict(membership_->lost());
          break;
        }
        if (capSeconds_ > 0.0 && t >= capSeconds_) {
          reason = "makespan_cap";
          break;
        }
      }
    }
    if (stop_) reason = "interrupted";
    return finish(cycle, reason);
  }

  // Each robot's commands from its ROS 2 interface: each takes effect the actuation delay
  // after it arrived. The agents' bundles carry what the referee reads besides the bodies:
  // their tokens (corridor conflicts), their modes and waypoints (the record), their loops.
  void takeCommands() {
    const double now = runNow();
    for (std::size_t i = 0; i < agents_; ++i) {
      if (watched_[i]) {
        // Played elsewhere: where it says it is, is where the referee sees it.
        for (const dds::RobotPose& p : watched_[i]->poll(now)) {
          if (std::isfinite(p.pose.pose.x) && std::isfinite(p.pose.pose.y))
            externalPose_[i] = Vec2(p.pose.pose.x, p.pose.pose.y);
        }
        continue;
      }
      for (const dds::BaseCommand& c : bases_[i]->poll(now)) {
        if (!std::isfinite(c.vx) || !std::isfinite(c.vy)) {
          if (badCommands_++ == 0)
            spdlog::warn("ignoring a command to agent {} that is not finite", i);
          continue;
        }
        Body& b = bodies_[i];
        const double at = std::max(now, b.lastCommand);
        b.base.command(at, corca::BaseCommand{c.vx, c.vy, c.omega});
        b.lastCommand = at;
        b.stopped = false;
      }
    }
    for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(statesReader_)) {
      if (auto stats = dds::loopStatsOf(bundle)) loopStats_[bundle.first_agent()] = *stats;
      samples_[bundle.first_agent()] = {bundle.samples_rejected(), bundle.samples_stale()};
      for (const idl::AgentState& raw : bundle.states()) {
        if (raw.id() < 0 || static_cast<std::size_t>(raw.id()) >= agents_) continue;
        const AgentState s = dds::fromIdl(raw);
        if (!std::isfinite(s.velocity.x()) || !std::isfinite(s.velocity.y())) {
          if (badCommands_++ == 0)
            spdlog::warn("ignoring a command to agent {} that is not finite", s.id);
          continue;
        }
        auto& last = states_[static_cast<std::size_t>(s.id)];
        if (s.step >= last.step) last = s;  // for the record: its mode and waypoint
      }
      // A bundle carries every token its agents hold: those it does not carry were released.
      auto& newest = newestBundle_[bundle.first_agent()];
      if (bundle.step() < newest) continue;
      newest = bundle.step();
      for (const idl::AgentState& raw : bundle.states())
        if (raw.id() >= 0 && static_cast<std::size_t>(raw.id()) < agents_) {
          tokens_[static_cast<std::size_t>(raw.id())].reset();
          handshakes_[static_cast<std::size_t>(raw.id())].clear();
        }
      for (const idl::CorridorToken& t : bundle.tokens())
        if (t.agent() >= 0 && static_cast<std::size_t>(t.agent()) < agents_)
          tokens_[static_cast<std::size_t>(t.agent())] = dds::fromIdl(t);
      // Under the handshake its tokens too: a grant is a hold, whether or not it is inside yet.
      for (const idl::HandshakeToken& raw : bundle.handshakes())
        if (auto t = dds::fromIdl(raw);
            t && t->agent >= 0 && static_cast<std::size_t>(t->agent) < agents_)
          handshakes_[static_cast<std::size_t>(t->agent)].push_back(std::move(*t));
    }
  }

  // Every body to run time t, then the referee's look between the step's ends: the closest
  // two centres, and pairs that came within the true diameter (closest approach, so a contact
  // between two integration steps is seen).
  void integrate(double t, double h) {
    for (std::size_t i = 0; i < agents_; ++i) {
      if (watched_[i]) continue;
      Body& b = bodies_[i];
      // A base stops when its agent has gone quiet (a watchdog on the command stream).
      if (!b.stopped && t - b.lastCommand > options_.commandTimeout) {
        b.base.command(std::max(t - h, b.lastCommand), corca::BaseCommand{});
        b.stopped = true;
      }
      b.base.advanceTo(t, h);
    }
    const Params& params = fleet_.world->params;
    const std::span<const AgentBody> sizes = fleet_.plan.bodies;
    const double diameter = 2.0 * params.radius;
    double largest = params.radius;
    for (const AgentBody& b : sizes) largest = std::max(largest, b.radius);
    const double near = 2.0 * largest + 2.0 * fastestSpeed(sizes, params) * h + 1.0;
    std::vector<std::uint64_t> touching;
    for (std::size_t i = 0; i < agents_; ++i) {
      const Vec2 a1 = positionOf(i);
      for (std::size_t j = i + 1; j < agents_; ++j) {
        const Vec2 b1 = positionOf(j);
        if (std::abs(a1.x() - b1.x()) > near || std::abs(a1.y() - b1.y()) > near) continue;
        const Approach a = closestApproach(previous_[i], a1, previous_[j], b1, h);
        minSeparation_ = std::min(minSeparation_, a.distance);
        // Two robots touch at the sum of their true radii.
        const double reach =
            uniform_ ? diameter : bodyAt(sizes, i, params).radius + bodyAt(sizes, j, params).radius;
        if (a.distance < reach) touching.push_back((std::uint64_t{i} << 32) | j);
      }
    }
    // A contact episode begins when a pair touches that did not at the previous step.
    for (std::uint64_t pair : touching)
      if (!std::binary_search(touchingBefore_.begin(), touchingBefore_.end(), pair)) ++contacts_;
    touchingBefore_ = std::move(touching);
    for (std::size_t i = 0; i < agents_; ++i) previous_[i] = positionOf(i);
  }

  // Where robot i truly is: its body, or for a base played elsewhere what it reported last
  // (its start before the first report).
  Vec2 positionOf(std::size_t i) const {
    if (!watched_[i]) return bodies_[i].base.pose().position;
    return externalPose_[i].value_or(fleet_.tasks[i].start);
  }

  // The poses every agent reads its own from (with noise that does not accumulate), the run's
  // start, and where each process listens.
  void publishFrame(double t) {
    const double stamp = 1e-9 * static_cast<double>(startNs_) + t / options_.speed;
    for (std::size_t i = 0; i < agents_; ++i) {
      if (!bases_[i]) continue;  // another program publishes its pose
      const BaseBody& b = bodies_[i].base;
      const Pose2 seen =
          publishedPose(noise_, static_cast<std::uint32_t>(i), poseFrames_, b.pose());
      bases_[i]->publishPose(robot::Pose2{seen.position.x(), seen.position.y(), seen.heading},
                             b.velocity().vx, b.velocity().vy, b.velocity().omega, stamp);
    }
    ++poseFrames_;
    // The tick says when cycle 0 is and where each process listens; once a second is enough.
    if (t > 0.0 && t < nextTick_) return;
    nextTick_ = t + 1.0;
    idl::Tick tick;
    tick.step(frames_++);
    tick.stop(false);
    tick.start_ns(startNs_);
    tick.time(t);
    // Where every robot truly is: what a loss verdict puts a lost robot's neighbours by.
    for (std::size_t i = 0; i < agents_; ++i) {
      const Vec2 at = positionOf(i);
      tick.positions().push_back(static_cast<float>(at.x()));
      tick.positions().push_back(static_cast<float>(at.y()));
    }
    for (const membership::HostedBlock& p : membership_->live()) {
      tick.process_first().push_back(p.first);
      tick.process_count().push_back(p.count);
      tick.bundles_due().push_back(0);
      tick.process_guid().insert(tick.process_guid().end(), p.host.begin(), p.host.end());
    }
    tickWriter_->write(&tick);
  }

  void observe(std::int64_t cycle) {
    std::vector<Vec2> positions(agents_), velocities(agents_);
    for (std::size_t i = 0; i < agents_; ++i) {
      positions[i] = positionOf(i);
      velocities[i] = watched_[i] ? states_[i].velocity : bodies_[i].base.worldVelocity();
    }
    monitor_->observe(cycle, positions, velocities);
    std::vector<CorridorToken> held;
    for (const auto& t : tokens_)
      if (t) held.push_back(*t);
    std::vector<HandshakeToken> handshakes;
    for (const auto& ofAgent : handshakes_)
      handshakes.insert(handshakes.end(), ofAgent.begin(), ofAgent.end());
    const std::int64_t before = monitor_->corridorConflicts();
    monitor_->observeTokens(held, handshakes);
    if (monitor_->corridorConflicts() > before)
      spdlog::error("cycle {}: a corridor entered from both sides", cycle);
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

  int finish(std::int64_t cycle, std::string cut) {
    if (verdict_) cut = verdict_->reason;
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
      for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(statesReader_)) {
        if (auto stats = dds::loopStatsOf(bundle)) loopStats_[bundle.first_agent()] = *stats;
        samples_[bundle.first_agent()] = {bundle.samples_rejected(), bundle.samples_stale()};
      }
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
    for (const auto& [first, counts] : samples_) {
      result.set_samples_rejected(result.samples_rejected() + counts[0]);
      result.set_samples_stale(result.samples_stale() + counts[1]);
    }
    if (!cut.empty()) {
      result.set_stop_reason(cut);
      result.set_success(false);
    }
    for (std::int32_t id : membership_->lost()) result.add_lost_agents(id);
    if (verdict_) result.set_stop_detail(verdict_->detail);
    if (!options_.fault.empty()) result.set_fault(options_.fault);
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
    rt.set_contacts(contacts_);
    rt.set_world_lag_max_ms(1e3 * worldLag_ / options_.speed);
    const std::string line = io::toJson(result);
    std::cout << line << "\n" << std::flush;
    if (!options_.resultPath.empty()) io::writeTextFile(options_.resultPath, line + "\n");
    if (record_) record_.reset();
    const bool aborted = verdict_ && verdict_->reason == "agent_lost";
    if (aborted) std::cerr << "corca-simhost: error: " << verdict_->detail << "\n";
    const int code = stop_ ? kExitInterrupted : aborted ? kExitRuntime : kExitOk;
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
  std::optional<membership::WallMembership> membership_;
  std::optional<membership::Verdict> verdict_;  // what ended the run, when membership did
  dds::PeerEvents peers_;  // discovery's news (dated by wallNow()), not yet fed
  std::optional<RunMonitor> monitor_;
  std::vector<Body> bodies_;
  std::vector<std::unique_ptr<dds::BaseLink>> bases_;     // per robot played here, its interface
  std::vector<std::unique_ptr<dds::RobotLink>> watched_;  // per robot played elsewhere
  std::vector<std::optional<Vec2>> externalPose_;
  std::vector<AgentState> states_;                               // newest from each agent
  std::vector<std::optional<CorridorToken>> tokens_;             // and its token
  std::map<std::int32_t, std::array<std::int64_t, 2>> samples_;  // per process: rejected, stale
  std::map<std::int32_t, LoopStats> loopStats_;                  // newest per process
  std::map<std::int32_t, std::int64_t> newestBundle_;  // cycle of each process's newest bundle
  // And each agent's handshake tokens, from its process's newest bundle.
  std::vector<std::vector<HandshakeToken>> handshakes_;
  std::optional<io::RecordWriter> record_;
  io::FrameEncoder encoder_;
  PoseNoise noise_;
  std::vector<Vec2> previous_;                 // every centre at the previous integration step
  std::vector<std::uint64_t> touchingBefore_;  // pairs (i << 32 | j) in contact then, sorted
  std::int32_t contacts_ = 0;
  Clock::time_point processStart_ = Clock::now();
  Clock::time_point start_;
  std::int64_t startNs_ = 0;
  std::int64_t frames_ = 0;       // ticks
  std::uint64_t poseFrames_ = 0;  // pose broadcasts
  double nextTick_ = 0.0;
  double startupSeconds_ = 0.0;
  double capSeconds_ = 0.0;
  double minSeparation_ = 1e9;
  bool uniform_ = true;    // every robot the parameters' size (the plan's bodies)
  double worldLag_ = 0.0;  // run s its integration fell behind its clock, at most
  std::int64_t badCommands_ = 0;
};

}  // namespace

int runWallWorld(const SimHostOptions& options, const std::atomic<bool>& stop) {
  WallWorld world(options, stop);
  return world.run();
}

}  // namespace corca::simhost
