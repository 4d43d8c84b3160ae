// corca-agent --clock wall (issue 21; docs/realtime.md): the agents of one robot (or a block of
// simulated ones) on the process's own steady clock. Every cycle, at start + k dt / speed, it
// reads the newest pose of each hosted robot and the newest state of each neighbour it has heard
// of, decides with the same AgentBlock as the lock-step runtime, commands the bases and
// publishes the states. It never waits for anybody: a late or silent neighbour only ages, which
// costs speed (its disc grows) and never safety.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "agent/agent_process.h"
#include "common/config/behaviour.h"
#include "common/engine/agent_block.h"
#include "common/engine/audience.h"
#include "common/intake/sample_gate.h"
#include "common/kinematics/trackable_velocities.h"
#include "common/kinematics/velocity_tracker.h"
#include "common/map/input_error.h"
#include "common/membership/wall_membership.h"
#include "common/realtime/cycle_schedule.h"
#include "common/realtime/neighbour_memory.h"
#include "common/robot/frames.h"
#include "common/robot/pose_filter.h"
#include "common/robot/pose_log.h"
#include "common/robot/ros_names.h"
#include "dds/convert.h"
#include "dds/fault_transport.h"
#include "dds/fleet_setup.h"
#include "dds/process_main.h"
#include "dds/ready_roster.h"
#include "dds/robot_link.h"
#include "dds/security_names.h"
#include "dds/setup_cache.h"
#include "dds/take.h"

namespace corca::agent {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using dds::blockName;

// A beacon (every process's states, to all) every this many cycles: what keeps everyone's idea
// of where the others are fresh enough to address the states of every cycle to neighbours only.
constexpr std::int64_t kBeaconCycles = 10;
// Loop statistics travel to the world with every this many bundles (and the last one).
constexpr std::int64_t kStatsCycles = 10;
// Under `--token-protocol step` only: tokens older than this many cycles count as released (the
// one-step rule over a network whose delay stays well below a cycle). The wall clock's default,
// the handshake of docs/corridor-tokens.md, has no such bound.
constexpr std::int64_t kTokenCycles = 2;
// m a reported pose may differ from where its predecessor and the speed limit allow: noise.
constexpr double kPoseSlack = 0.05;

// m a neighbour's published position may lie beyond where its speed allows since its previous
// one (common/intake/sample_gate.h): each is a filtered pose (kPoseSlack at either end) moved on
// by the command the base has not fully followed yet (acceleration limits, actuation delay).
constexpr double kGateSlack = 0.25;

class WallAgent {
 public:
  WallAgent(const AgentOptions& options, const std::atomic<bool>& stop)
      : options_(options),
        stop_(stop),
        faultLinks_(dds::faultLinksFor(options.faults, options.first)),
        participant_(busOptions(options, faultLinks_)) {
    setupReader_ = participant_.reader(dds::TopicKind::kSetup, wakeup_);
    tickReader_ = participant_.reader(dds::TopicKind::kTick, wakeup_);
    beaconReader_ = participant_.reader(dds::TopicKind::kBeacon, wakeup_);
    readyWriter_ = participant_.writer(dds::TopicKind::kReady);
    statesWriter_ = participant_.writer(dds::TopicKind::kStates);
    beaconWriter_ = participant_.writer(dds::TopicKind::kBeacon);
  }

  int run() {
    fleet_ = dds::obtainFleet(setupReader_, wakeup_, options_.process, options_.setupCache, stop_,
                              name());
    const Params& params = fleet_.world->params;
    const auto agents = static_cast<std::int32_t>(fleet_.tasks.size());
    if (options_.first + options_.count > agents)
      throw std::runtime_error(membership::notInPlanText(options_.first, options_.count, agents));
    if (behaviourOf(params.algorithm).fallback)
      throw std::runtime_error(std::string("--clock wall does not run the -MAPF fallback yet (") +
                               algorithmName(params.algorithm) + "); use --clock lockstep");
    inboxReader_ = participant_.inboxReader(options_.first, wakeup_);
    block_.emplace(fleet_.world, fleet_.tasks, fleet_.plan, options_.first, options_.count);
    // The wall clock's corridor tokens: the handshake unless told otherwise.
    if (fleet_.world->params.tokenProtocolOr(TokenProtocol::kHandshake) ==
        TokenProtocol::kHandshake)
      block_->useHandshakes(fleet_.plan);
    book_.emplace(params, fleet_.plan);
    // Robots of different speeds (the plan's bodies): aged states grow at the fleet's fastest.
    fastest_ = fastestSpeed(fleet_.plan.bodies, params);
    memory_.emplace(AgingRule{params.dt, fastest_, options_.clockSkew});
    gate_.emplace(intake::boundsOf(fleet_.world->grid, fastest_, kGateSlack), fleet_.tasks.size());
    for (const AgentTask& t : fleet_.tasks) known_.push_back(t.start);
    commands_.assign(block_->size(), Vec2::Zero());
    poseTime_.assign(block_->size(), 0.0);
    blind_.assign(block_->size(), false);
    headings_.assign(block_->size(), 0.0);
    baseCommands_.assign(block_->size(), BaseCommand{});
    tracker_.kind = *parseBaseKind(options_.base);
    tracker_.limits.maxSpeed = params.maxSpeed;
    tracker_.cycle = params.dt;
    tracker_.delay = options_.actuationDelay;
    if (auto bad = checkTrackerConfig(tracker_))
      throw std::runtime_error(name() + ": the base: " + *bad);
    // Each robot's base is held to its own speed; a differential one's radius, margin and eps
    // must leave one-cell passages open (issue 21 item 3).
    for (std::int32_t id = options_.first; id < options_.first + options_.count; ++id) {
      const AgentBody body = bodyAt(fleet_.plan.bodies, static_cast<std::size_t>(id), params);
      trackers_.push_back(tracker_);
      trackers_.back().limits.maxSpeed = body.maxSpeed;
      const double eps = tracker_.kind == BaseKind::kDifferential ? tracker_.trackingError : 0.0;
      if (auto bad = checkBody(body, params, eps))
        throw InputError(
            fleet_.scenName, 0,
            "agent " + std::to_string(id) + ": " + *bad + " (--base " + options_.base + ")");
    }
    for (std::int32_t id = options_.first; id < options_.first + options_.count; ++id) {
      const robot::PoseFilterParams hygiene{
          trackers_[static_cast<std::size_t>(id - options_.first)].limits.maxSpeed, kPoseSlack,
          options_.poseTimeout / options_.speed, 10};
      dds::RobotInterfaceOptions link = dds::interfaceOf(options_.robot, id);
      link.odom_to_map = odomOrigin(fleet_.tasks[static_cast<std::size_t>(id)].start);
      spdlog::info("{}: agent {}: {}", name(), id, dds::describeInterface(link));
      robots_.push_back(std::make_unique<dds::RobotLink>(participant_.domainParticipant(), link));
      poseFilters_.emplace_back(hygiene);
    }

    idl::Ready ready;
    ready.first_agent(options_.first);
    ready.agent_count(options_.count);
    ready.run_id(fleet_.runId);
    ready.pid(static_cast<std::int32_t>(::getpid()));
    readyWriter_->write(&ready);
    spdlog::info("{}: ready for run {} (wall clock, x{})", name(), fleet_.runId, options_.speed);

    if (!awaitStart()) return kExitInterrupted;
    return loop();
  }

 private:
  static dds::BusOptions busOptions(const AgentOptions& o,
                                    std::shared_ptr<dds::FaultLinks> faults) {
    dds::BusOptions b = o.process.bus;
    b.name = "corca-agent " + blockName(o.first, o.count);
    if (!b.security.empty())
      b.securityPartition = dds::security::agentIdentity(o.first, o.count).partition();
    b.faults = std::move(faults);
    return b;
  }
  std::string name() const { return blockName(options_.first, options_.count); }

  // Where a robot starting at `start` has its odometry frame (--odom-origin; checked by main).
  robot::FrameMap odomOrigin(const Vec2& start) const {
    if (options_.odomOrigin == "start") return robot::FrameMap{{start.x(), start.y(), 0.0}};
    std::string error;
    if (options_.odomOrigin.empty()) return robot::FrameMap{};
    return robot::parseFrameMap(options_.odomOrigin, error).value_or(robot::FrameMap{});
  }

  // The world's first frame says when cycle 0 is, on the system clock; the loop runs on the
  // steady clock from the moment that corresponds to.
  bool awaitStart() {
    const auto deadline =
        Clock::now() + std::chrono::duration<double>(options_.process.waitSeconds);
    std::uint64_t seen = wakeup_.count();
    while (!stop_) {
      takeTicks();
      if (tick_) {
        const auto system = std::chrono::system_clock::now().time_since_epoch();
        const auto offset = std::chrono::nanoseconds(tick_->start_ns()) -
                            std::chrono::duration_cast<std::chrono::nanoseconds>(system);
        start_ = Clock::now() + offset;
        startSystem_ = 1e-9 * static_cast<double>(tick_->start_ns());
        if (faultLinks_) faultLinks_->setClock(start_, options_.speed);
        return true;
      }
      if (Clock::now() > deadline)
        throw std::runtime_error(name() + ": no start from the world within " +
                                 std::to_string(options_.process.waitSeconds) + " s (domain " +
                                 std::to_string(options_.process.bus.domain) + ")");
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    return false;
  }

  // Wall seconds since cycle 0's start.
  double wallNow() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  int loop() {
    const Params& params = fleet_.world->params;
    const CycleSchedule schedule(0.0, params.dt / options_.speed);
    LoopTimer timer(schedule);
    timer_ = &timer;
    for (std::int64_t k = schedule.next(-1, wallNow());; k = schedule.next(k, wallNow())) {
      std::this_thread::sleep_until(start_ +
                                    std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(schedule.startOf(k))));
      if (stop_) return kExitInterrupted;
      timer.started(k, wallNow());
      takeTicks();
      if (tick_ && tick_->stop()) {
        spdlog::info("{}: run over ({})", name(), tick_->stop_reason());
        if (faultLinks_) spdlog::info("{}: {}", name(), faultLinks_->summary());
        publish(k, true,
                memory_->view(static_cast<double>(k) * fleet_.world->params.dt, options_.first,
                              options_.count));
        statesWriter_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
        if (dds::canLeaveNow(options_.process.bus.transport)) dds::leaveNow(0);
        return 0;
      }
      cycle(k);
      timer.published(k, wallNow());
    }
  }

  void takeTicks() {
    for (auto& [tick, info] : dds::takeAll<idl::Tick>(tickReader_))
      if (!tick_ || tick.stop() || tick.time() >= tick_->time()) tick_ = std::move(tick);
    if (tick_ && !tick_->stop())
      for (const membership::HostedBlock& b : dds::layoutOf(*tick_)) blocks_[b.first] = b.count;
    if (tick_ && !tick_->stop() && memory_) noteLosses(*tick_);
    // The fault transport knows the other agent processes by the hosts the world lists.
    if (tick_ && faultLinks_)
      faultLinks_->setProcesses(tick_->process_first(), tick_->process_guid());
  }

  // The world leaves the processes it has found lost out of its frames' layout (the run's loss
  // verdict, membership/wall_membership.h): their robots have stopped, so they are frozen where
  // they could be by now, and never move again in this agent's view.
  void noteLosses(const idl::Tick& tick) {
    const double now = wallNow() * options_.speed;
    for (std::int32_t id : membership::agentsOutside(fleet_.tasks.size(), dds::layoutOf(tick))) {
      if (!lost_.insert(id).second) continue;
      if (block_->hosts(id)) {
        // The others treat its robots as stopped for good: make it so before leaving.
        std::fill(baseCommands_.begin(), baseCommands_.end(), BaseCommand{});
        commandBases(now);
        throw std::runtime_error(name() + ": the world has given agent " + std::to_string(id) +
                                 " up as lost; stopping");
      }
      spdlog::info("{}: agent {} lost: a static obstacle from now on", name(), id);
      // Its robot has stopped: its corridor claims and grants bind nobody any more.
      if (block_->handshaking()) block_->memberLost(id);
      const auto at = static_cast<std::size_t>(id) * 2;
      if (tick.positions().size() == 2 * fleet_.tasks.size())
        memory_->lose(id, now, Vec2(tick.positions()[at], tick.positions()[at + 1]));
      else
        memory_->lose(id, now);
    }
  }

  void cycle(std::int64_t k) {
    const Params& params = fleet_.world->params;
    const double now = static_cast<double>(k) * params.dt;  // run time of this cycle
    hearPeers(now);
    sense(now);
    const std::vector<AgentState>& view = memory_->view(now, options_.first, options_.count);
    noteAges(view);

    LocalBus bus(fleet_.world->grid.width() * params.cellSize,
                 fleet_.world->grid.height() * params.cellSize,
                 params.observationRange + std::min(memory_->largestUncertainty(), 1e3));
    block_->publishTo(bus, k);
    for (const AgentState& s : view) bus.publish(s);
    for (const auto& [agent, byCycle] : tokens_) {
      const auto it = byCycle.upper_bound(k - 1);
      if (it == byCycle.begin()) continue;
      const auto& [sent, token] = *std::prev(it);
      if (sent >= k - kTokenCycles) bus.publish(token);
    }
    // Handshake tokens as they came, however late or out of order: each handshake keeps only the
    // newest of every sender, and silence releases nothing.
    for (HandshakeToken& t : handshakesHeard_) bus.publish(std::move(t));
    handshakesHeard_.clear();
    bus.advance();
    if (tracker_.kind == BaseKind::kDifferential) {
      for (std::size_t i = 0; i < block_->size(); ++i)
        block_->limitVelocities(
            i, trackableSet(trackers_[i], headings_[i], baseCommands_[i]).halfPlanes);
    }
    block_->decide(k, bus);

    const auto& decisions = block_->lastDecisions();
    for (std::size_t i = 0; i < block_->size(); ++i) {
      if (blind_[i]) {
        baseCommands_[i] = BaseCommand{};
        commands_[i] = Vec2::Zero();
        continue;
      }
      // The base follows ORCA's velocity within its limits; a differential one within eps of it
      // (its ORCA kept to the velocities it can track). Neighbours hear the velocity it
      // follows: the base's own for a holonomic one, ORCA's for a differential one.
      // Parked, a differential base stands still: to correct the last centimetres sideways it
      // would have to turn in place, and it would chase the pose noise for ever.
      const bool parkedDiff =
          tracker_.kind == BaseKind::kDifferential && decisions[i].mode == AgentMode::kParked;
      const Vec2 u = parkedDiff ? Vec2::Zero() : decisions[i].velocity;
      baseCommands_[i] = trackVelocity(trackers_[i], u, headings_[i], baseCommands_[i]);
      commands_[i] = tracker_.kind == BaseKind::kDifferential
                         ? u
                         : worldVelocity(baseCommands_[i], headings_[i]);
    }
    block_->command(commands_);
    commandBases(now);
    publish(k, false, view);
  }

  // Every state addressed to this block, and the beacons, into the neighbour memory; tokens by
  // the cycle they were sent in.
  void hearPeers(double now) {
    const double dt = fleet_.world->params.dt;
    const auto hearBundle = [&](const idl::StateBundle& b) {
      for (const idl::AgentState& raw : b.states()) {
        const AgentState s = dds::fromIdl(raw);
        if (block_->hosts(s.id)) continue;
        const double time = static_cast<double>(s.step) * dt;
        // A rejected state leaves the neighbour's last one ageing in the memory: a disc that
        // grows at max speed until credible states come again.
        const auto size = blocks_.find(b.first_agent());
        const intake::GateAnswer answer = gate_->admit(
            s, time,
            intake::SenderBlock{b.first_agent(), size == blocks_.end() ? 0 : size->second});
        if (answer.admission != intake::Admission::kAccepted) {
          if (answer.firstFromSender)
            spdlog::warn(
                "{}: dropping a state from the process of agent {}: {} (further ones "
                "counted)",
                name(), b.first_agent(), answer.reason);
          continue;
        }
        if (memory_->hear(s, time, now) == NeighbourMemory::Heard::kClockAhead &&
            clockWarned_.insert(s.id).second)
          spdlog::warn(
              "{}: agent {}'s clock runs {:.3f} s ahead, beyond the skew bound; treated as stale",
              name(), s.id, time - now);
      }
      for (const idl::CorridorToken& t : b.tokens()) {
        if (t.agent() < 0 || static_cast<std::size_t>(t.agent()) >= fleet_.tasks.size() ||
            block_->hosts(t.agent()))
          continue;
        auto& byCycle = tokens_[t.agent()];
        byCycle[t.sent_step()] = dds::fromIdl(t);
        while (byCycle.size() > 4) byCycle.erase(byCycle.begin());
      }
      for (const idl::HandshakeToken& raw : b.handshakes())
        if (auto t = dds::fromIdl(raw); t && !block_->hosts(t->agent))
          handshakesHeard_.push_back(std::move(*t));
    };
    for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(inboxReader_)) hearBundle(bundle);
    for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(beaconReader_))
      if (bundle.first_agent() != options_.first) hearBundle(bundle);
  }

  // Each hosted robot's pose now: the newest its base reported that the pose rules accept,
  // moved on by the command the robot has held since (stamps are the robots' system clock,
  // converted to run time). No accepted pose for poseTimeout makes the robot blind: it is told
  // to stop until poses come again.
  void sense(double now) {
    const double speed = options_.speed;
    for (std::size_t i = 0; i < block_->size(); ++i) {
      const std::int32_t id = options_.first + static_cast<std::int32_t>(i);
      const std::string who = "agent " + std::to_string(id);
      for (const dds::RobotPose& p : robots_[i]->poll(now / speed)) {
        robot::StampedPose sample = p.pose;
        sample.stamp = (sample.stamp - startSystem_) * speed;
        const robot::PoseOutcome outcome = poseFilters_[i].offer(sample);
        if (auto warning = robot::poseWarning(who, outcome))
          spdlog::warn("{}: {}", name(), *warning);
      }
      if (const auto& pose = poseFilters_[i].pose(); pose && pose->stamp > poseTime_[i]) {
        poseTime_[i] = pose->stamp;
        headings_[i] = pose->pose.yaw;
        const double age = std::clamp(now - pose->stamp, 0.0, fleet_.world->params.dt);
        block_->sense(i, Vec2(pose->pose.x, pose->pose.y) + commands_[i] * age);
      }
      const bool blind = poseFilters_[i].blind(now / speed);
      if (blind && !blind_[i])
        spdlog::warn("{}: {} has no pose (none for {:.2f} s of run time): stopping it", name(), who,
                     now - poseTime_[i]);
      if (!blind && blind_[i]) spdlog::info("{}: {} has poses again", name(), who);
      blind_[i] = blind;
    }
  }

  // Each base's command, in its own frame (ROS 2's cmd_vel: linear x ahead, y to the left).
  void commandBases(double now) {
    const double stamp = startSystem_ + now / options_.speed;
    for (std::size_t i = 0; i < block_->size(); ++i) {
      const BaseCommand& c = baseCommands_[i];
      robots_[i]->publishCommand(c.vx, c.vy, c.omega, stamp);
    }
  }

  // The ages of the neighbour states within reach of a hosted agent: what decisions used.
  void noteAges(const std::vector<AgentState>& view) {
    const double range = fleet_.world->params.observationRange;
    const auto& ages = memory_->ages();
    for (std::size_t n = 0; n < view.size(); ++n) {
      for (std::size_t i = 0; i < block_->size(); ++i) {
        const double reach = range + view[n].uncertainty;
        if (absSq(view[n].position - block_->positions()[i]) < reach * reach) {
          ageStats_.add(ages[n]);
          break;
        }
      }
    }
  }

  // `view`: the neighbour memory's view of cycle k (what the decisions used).
  void publish(std::int64_t k, bool last, const std::vector<AgentState>& view) {
    const Params& params = fleet_.world->params;
    // Where everyone may be: hosted agents exactly, the others as the memory has them.
    std::vector<double> slack(known_.size(), 0.0);
    const double now = static_cast<double>(k) * params.dt;
    for (std::size_t j = 0; j < known_.size(); ++j) slack[j] = fastest_ * now;
    for (const AgentState& s : view) {
      const auto j = static_cast<std::size_t>(s.id);
      known_[j] = s.position;
      slack[j] = s.uncertainty;
    }
    for (double& s : slack) s += 2.0 * fastest_ * params.dt;
    AgentSet audience(known_.size());
    const auto& decisions = block_->lastDecisions();
    for (std::size_t i = 0; i < block_->size(); ++i) {
      const CorridorToken* token = decisions[i].token ? &*decisions[i].token : nullptr;
      book_->addressWithin(block_->positions()[i], token, known_, slack, audience);
    }
    for (const HandshakeToken& t : block_->handshakeTokens())
      for (const std::int32_t user : book_->corridorUsers(t.corridor)) audience.insert(user);
    audience.erase(options_.first, options_.count);

    idl::StateBundle bundle;
    bundle.first_agent(options_.first);
    bundle.step(k);
    bundle.audience(audience.words());
    for (const AgentState& s : block_->states(k)) bundle.states().push_back(dds::toIdl(s));
    for (const CorridorToken& t : block_->tokens()) bundle.tokens().push_back(dds::toIdl(t, k));
    for (const HandshakeToken& t : block_->handshakeTokens())
      bundle.handshakes().push_back(dds::toIdl(t));
    bundle.samples_rejected(gate_->rejected());
    bundle.samples_stale(gate_->stale());
    if (last || k % kStatsCycles == 0) {
      LoopStats stats = timer_->stats();
      stats.stateAge = ageStats_;
      dds::addLoopStats(stats, bundle);
    }
    write(statesWriter_, bundle);
    if (last) return;
    if (k % kBeaconCycles == 0) write(beaconWriter_, bundle);
    if (!tick_) return;
    for (std::size_t p = 0; p < tick_->process_first().size(); ++p) {
      const std::int32_t first = tick_->process_first()[p];
      if (first != options_.first && audience.intersects(first, tick_->process_count()[p]))
        write(participant_.inboxWriter(first), bundle);
    }
  }

  void write(fdds::DataWriter* writer, idl::StateBundle& bundle) {
    if (writer->write(&bundle, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown) !=
        ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(name() + ": cannot publish the states of cycle " +
                               std::to_string(bundle.step()));
  }

  AgentOptions options_;
  const std::atomic<bool>& stop_;
  dds::Wakeup wakeup_;
  std::shared_ptr<dds::FaultLinks> faultLinks_;  // under --fault: the transport's (before it)
  dds::Participant participant_;
  fdds::DataReader* setupReader_ = nullptr;
  fdds::DataReader* tickReader_ = nullptr;
  fdds::DataReader* beaconReader_ = nullptr;
  fdds::DataReader* inboxReader_ = nullptr;
  fdds::DataWriter* readyWriter_ = nullptr;
  fdds::DataWriter* statesWriter_ = nullptr;
  fdds::DataWriter* beaconWriter_ = nullptr;
  dds::Fleet fleet_;
  std::optional<AgentBlock> block_;
  std::optional<AddressBook> book_;
  std::optional<NeighbourMemory> memory_;
  std::optional<idl::Tick> tick_;  // the world's newest frame
  std::set<std::int32_t> lost_;    // agents the world has given up
  Clock::time_point start_;
  const LoopTimer* timer_ = nullptr;
  DurationHistogram ageStats_{LoopStats::kStateAgeBinSeconds};
  std::vector<Vec2> known_;       // every agent's position as last known here
  std::vector<Vec2> commands_;    // per hosted agent, the velocity its base was last told
  std::vector<double> poseTime_;  // run time of its newest pose
  std::vector<bool> blind_;
  std::vector<std::unique_ptr<dds::RobotLink>> robots_;  // per hosted agent, its base
  std::vector<robot::PoseFilter> poseFilters_;
  std::vector<double> headings_;           // per hosted agent, from its newest pose
  std::vector<BaseCommand> baseCommands_;  // per hosted agent, in its base's frame
  TrackerConfig tracker_;

  std::vector<TrackerConfig> trackers_;  // per hosted agent: tracker_ at its body's speed
  double fastest_ = 0.0;                 // the fleet's fastest maximum speed

  double startSystem_ = 0.0;  // cycle 0 on the system clock (s since the epoch)
  std::map<std::int32_t, std::map<std::int64_t, CorridorToken>> tokens_;  // by sender, cycle
  std::vector<HandshakeToken> handshakesHeard_;  // since the last cycle, any order
  std::set<std::int32_t> clockWarned_;
  std::optional<intake::SampleGate> gate_;
  std::map<std::int32_t, std::int32_t> blocks_;  // every block a frame announced: first -> count
};

}  // namespace

int runWallAgent(const AgentOptions& options, const std::atomic<bool>& stop) {
  WallAgent agent(options, stop);
  return agent.run();
}

}  // namespace corca::agent
