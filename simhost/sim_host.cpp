#include "simhost/sim_host.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/config/behaviour.h"
#include "common/engine/audience.h"
#include "common/engine/run_monitor.h"
#include "common/intake/sample_gate.h"
#include "common/membership/run_membership.h"
#include "dds/convert.h"
#include "dds/fleet_setup.h"
#include "dds/peer_events.h"
#include "dds/process_main.h"
#include "dds/ready_roster.h"
#include "dds/security.h"
#include "dds/take.h"
#include "io/map_files.h"
#include "io/plan_io.h"
#include "io/record_io.h"
#include "io/result_io.h"
#include "io/run_recorder.h"

namespace corca::simhost {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using membership::RunMembership;
using membership::StepActions;
using membership::Verdict;

using dds::idList;

class SimHost {
 public:
  SimHost(const SimHostOptions& options, const std::atomic<bool>& stop)
      : options_(options), stop_(stop), participant_(busOptions(options)) {
    setupReader_ = participant_.reader(dds::TopicKind::kSetup, wakeup_);
    readyReader_ = participant_.reader(dds::TopicKind::kReady, wakeup_);
    statesReader_ = participant_.reader(dds::TopicKind::kStates, wakeup_);
    tickWriter_ = participant_.writer(dds::TopicKind::kTick);
    readyWriter_ = participant_.writer(dds::TopicKind::kReady);
    peers_.listen(
        participant_, [this] { return now(); }, &wakeup_);
  }

  int run() {
    const auto& flags = options_.process;
    fleet_ = dds::awaitSetup(setupReader_, wakeup_, flags.bus.domain, flags.waitSeconds, stop_);
    const Params& params = fleet_.world->params;
    agents_ = fleet_.tasks.size();
    std::vector<Vec2> goals;
    for (const AgentTask& t : fleet_.tasks) goals.push_back(t.goal);
    monitor_.emplace(fleet_.world->grid, params, goals);
    // Robots of different sizes: contacts at the sum of their true radii (the plan's bodies).
    if (!uniformBodies(fleet_.plan.bodies, params)) monitor_->useRadii(radiiOf(fleet_.plan.bodies));
    gate_.emplace(intake::boundsOf(fleet_.world->grid, fastestSpeed(fleet_.plan.bodies, params)),
                  agents_);
    book_.emplace(params, fleet_.plan);
    // Where everyone is before the first bundle: a process lost before it sent one stands here.
    states_.assign(agents_, AgentState{});
    for (std::size_t i = 0; i < agents_; ++i) {
      states_[i].id = static_cast<std::int32_t>(i);
      states_[i].position = fleet_.tasks[i].start;
    }
    phases_.assign(agents_, 0);

    idl::Ready ready;
    ready.first_agent(-1);
    ready.run_id(fleet_.runId);
    ready.pid(static_cast<std::int32_t>(::getpid()));
    readyWriter_->write(&ready);
    awaitProcesses();
    spdlog::info("{} agents in {} processes; stepping", agents_, membership_->blocks().size());

    std::optional<Verdict> abort = collect(0);
    if (!abort && !options_.recordPath.empty()) {
      record_.emplace(options_.recordPath,
                      io::recordHeader(fleet_.mapName, fleet_.scenName, *fleet_.world, fleet_.tasks,
                                       fleet_.plan, options_.recordEvery));
      recordFrame(0);
    }
    const auto start = Clock::now();
    startupSeconds_ = std::chrono::duration<double>(start - processStart_).count();
    std::int64_t step = 0;
    // From here on every way out writes a result naming its reason (issue 24, item 4): a signal,
    // an error while stepping, as well as the run's own end.
    try {
      while (!abort && !monitor_->finished() && !stop_) {
        if (options_.realtime) {
          std::this_thread::sleep_until(start +
                                        std::chrono::duration<double>(static_cast<double>(step) *
                                                                      params.dt / options_.speed));
        }
        publishTick(step, false, "");
        abort = collect(step + 1);
        if (abort) break;
        ++step;
        observe(step);
        if (record_) {
          encoder_.noteContacts(*monitor_);
          if (step % options_.recordEvery == 0 || monitor_->finished()) recordFrame(step);
        }
        if (membership_->onlyLostRemain(monitor_->atGoal())) break;
      }
    } catch (const std::exception& e) {
      abort = Verdict{"internal_error", "at step " + std::to_string(step) + ": " + e.what(), {}};
    }
    if (!abort && stop_ && !monitor_->finished())
      abort = Verdict{"interrupted", "stopped by a signal at step " + std::to_string(step), {}};
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    return finish(step, wall, abort);
  }

 private:
  static dds::BusOptions busOptions(const SimHostOptions& o) {
    dds::BusOptions b = o.process.bus;
    b.name = "corca-simhost";
    return b;
  }

  // Seconds since the process started: the membership protocol's clock.
  membership::Time now() const {
    return std::chrono::duration<double>(Clock::now() - processStart_).count();
  }

  void awaitProcesses() {
    const std::vector<membership::HostedBlock> blocks =
        dds::awaitAgents(readyReader_, wakeup_, agents_, fleet_.runId, options_.process, stop_);
    const double lease = options_.process.bus.leaseSeconds;
    membership_.emplace(blocks, fleet_.runId,
                        membership::Timing{lease / 2.0, options_.process.waitSeconds, "s"},
                        options_.tolerateLoss);
  }

  // Ready notes seen mid-run: a restarted process announcing itself, or a stranger.
  void feedReadyNotes() {
    for (auto& [note, info] : dds::takeAll<idl::Ready>(readyReader_)) {
      if (!senders_.speaksFor(dds::writerPrefix(info), note.first_agent(), note.agent_count()))
        continue;
      const std::string who = dds::blockName(note.first_agent(), note.agent_count()) + " (pid " +
                              std::to_string(note.pid()) + ")";
      switch (membership_->announce(dds::noteOf(note), dds::peerOf(dds::writerPrefix(info)))) {
        case RunMembership::Announcement::kForeign:
          spdlog::warn("ignoring {}: not a process of run {}", who, fleet_.runId);
          break;
        case RunMembership::Announcement::kCandidate:
          spdlog::info("{} announced itself: a restart, or a duplicate", who);
          break;
        case RunMembership::Announcement::kRepeat:
          break;
      }
    }
  }

  // Carries out what the membership protocol decided for `step`.
  void carryOut(StepActions& actions, std::int64_t step) {
    for (const StepActions::Rejoin& r : actions.rejoined)
      spdlog::warn("{} back (pid {}) at step {}", idList(r.ids), r.pid, step);
    if (!actions.lostNow.empty())
      spdlog::warn("lost {} (no news for {} s)", idList(actions.lostNow),
                   options_.process.bus.leaseSeconds);
    auto& got = inbox_[step];
    for (const StepActions::Fill& fill : actions.fills) {
      if (fill.kind == StepActions::Fill::Kind::kStranger)
        got[fill.first] = std::move(strangers_.at(fill.first));
      else
        got[fill.first] = ghostBundle(*blockOf(fill.first), step);
    }
    for (const StepActions::Rejoin& r : actions.rejoined) strangers_.erase(r.ids.front());
  }

  const membership::Block* blockOf(std::int32_t first) const {
    for (const membership::Block& b : membership_->blocks())
      if (b.first == first) return &b;
    return nullptr;
  }

  // Waits for the bundle of `step` from every live process.
  std::optional<Verdict> collect(std::int64_t step) {
    membership_->beginStep(step, now());
    std::uint64_t seen = wakeup_.count();
    for (;;) {
      for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(statesReader_)) {
        const std::int32_t first = bundle.first_agent();
        const membership::Block* claimed = blockOf(first);
        if (claimed && !senders_.speaksFor(dds::writerPrefix(info), first, claimed->count))
          continue;
        switch (
            membership_->bundleSeen(first, bundle.step(), dds::peerOf(dds::writerPrefix(info)))) {
          case RunMembership::Fate::kHosted:
            inbox_[bundle.step()][first] = std::move(bundle);
            break;
          case RunMembership::Fate::kStranger:
            strangers_[first] = std::move(bundle);
            break;
          case RunMembership::Fate::kStale:
          case RunMembership::Fate::kUnknown:
            break;
        }
      }
      feedReadyNotes();
      peers_.feed(*membership_);
      StepActions actions = membership_->poll(now(), stop_);
      carryOut(actions, step);
      if (actions.abort) return actions.abort;
      if (actions.complete) break;
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    tokens_.assign(agents_, std::nullopt);
    handshakes_.clear();
    for (auto& [first, bundle] : inbox_[step]) {
      const intake::SenderBlock sender{first, blockSize(first)};
      for (const idl::AgentState& s : bundle.states()) {
        const AgentState state = dds::fromIdl(s);
        const intake::GateAnswer answer =
            gate_->admit(state, static_cast<double>(state.step) * fleet_.world->params.dt, sender);
        if (answer.admission != intake::Admission::kAccepted) {
          // The referee keeps the agent where it was last credibly seen.
          if (answer.firstFromSender)
            spdlog::warn("dropping a state from the process of agent {}: {} (further ones counted)",
                         first, answer.reason);
          continue;
        }
        states_[static_cast<std::size_t>(s.id())] = state;
        phases_[static_cast<std::size_t>(s.id())] = s.fallback_phase();
      }
      samples_[first] = {bundle.samples_rejected(), bundle.samples_stale()};
      mapfCounts_[first] = {bundle.mapf_calls(), bundle.mapf_agents(),
                            bundle.mapf_solve_failures()};
      mapfSolveMs_[first] = bundle.mapf_solve_ms();
      for (const idl::GroupKey& k : bundle.mapf_timed_out())
        timedOut_.emplace(k.initiator(), k.request_step());
      for (const idl::CorridorToken& t : bundle.tokens())
        if (t.agent() >= 0 && static_cast<std::size_t>(t.agent()) < agents_)
          tokens_[static_cast<std::size_t>(t.agent())] = dds::fromIdl(t);
      for (const idl::HandshakeToken& t : bundle.handshakes())
        if (auto token = dds::fromIdl(t)) handshakes_.push_back(std::move(*token));
    }
    countConflicts(step);
    return std::nullopt;
  }

  std::int32_t blockSize(std::int32_t first) const {
    for (const membership::Block& b : membership_->blocks())
      if (b.first == first) return b.count;
    return 0;
  }

  // A lost process's agents stand where they were last seen, so the others keep stepping.
  idl::StateBundle ghostBundle(const membership::Block& p, std::int64_t step) {
    idl::StateBundle b;
    b.first_agent(p.first);
    b.step(step);
    AgentSet audience(agents_);
    std::vector<Vec2> positions;
    for (const AgentState& s : states_) positions.push_back(s.position);
    for (std::int32_t id = p.first; id < p.first + p.count; ++id) {
      AgentState s = states_[static_cast<std::size_t>(id)];
      s.step = step;
      s.velocity = Vec2::Zero();
      s.preferredVelocity = Vec2::Zero();
      s.waitingCorridor = -1;
      book_->address(s.position, nullptr, positions, audience);
      b.states().push_back(dds::toIdl(s));
    }
    audience.erase(p.first, p.count);
    b.audience(audience.words());
    for (const membership::Block& q : membership_->blocks())
      if (!q.lost && audience.intersects(q.first, q.count))
        participant_.inboxWriter(q.first)->write(&b);
    return b;
  }

  // The protocol's guarantee, checked across processes with the in-process engine's rule:
  // never both directions inside one corridor.
  void countConflicts(std::int64_t step) {
    std::vector<CorridorToken> held;
    for (const auto& t : tokens_)
      if (t) held.push_back(*t);
    const std::int64_t before = monitor_->corridorConflicts();
    monitor_->observeTokens(held, handshakes_);
    if (monitor_->corridorConflicts() > before)
      spdlog::error("step {}: a corridor entered from both sides", step);
  }

  void publishTick(std::int64_t step, bool stop, const std::string& reason) {
    idl::Tick tick;
    tick.step(step);
    tick.stop(stop);
    tick.stop_reason(reason);
    if (!stop) {
      std::vector<float>& positions = tick.positions();
      positions.reserve(2 * agents_);
      for (const AgentState& s : states_) {
        positions.push_back(static_cast<float>(s.position.x()));
        positions.push_back(static_cast<float>(s.position.y()));
      }
      for (const membership::Block& p : membership_->blocks()) {
        if (p.lost) continue;
        std::int32_t due = 0;
        for (const auto& [first, bundle] : inbox_[step])
          if (AgentSet::fromWords(bundle.audience()).intersects(p.first, p.count)) ++due;
        tick.process_first().push_back(p.first);
        tick.process_count().push_back(p.count);
        tick.bundles_due().push_back(due);
        tick.process_guid().insert(tick.process_guid().end(), p.host.begin(), p.host.end());
      }
      inbox_.erase(inbox_.begin(), inbox_.lower_bound(step));
    }
    tickWriter_->write(&tick);
  }

  void observe(std::int64_t step) {
    positions_.resize(agents_);
    velocities_.resize(agents_);
    for (std::size_t i = 0; i < agents_; ++i) {
      positions_[i] = states_[i].position;
      velocities_[i] = states_[i].velocity;
    }
    monitor_->observe(step, positions_, velocities_);
  }

  void recordFrame(std::int64_t step) {
    std::vector<io::RecordedAgent> agents(agents_);
    for (std::size_t i = 0; i < agents_; ++i)
      agents[i] = io::RecordedAgent{states_[i].position, states_[i].mode, states_[i].waypoint,
                                    tokens_[i],          phases_[i],      states_[i].fallbackGroup};
    record_->write(encoder_.encode(step, agents, *monitor_,
                                   behaviourOf(fleet_.world->params.algorithm).fallback));
  }

  int finish(std::int64_t step, double wall, std::optional<Verdict> abort) {
    const bool aborted = abort.has_value();
    if (!abort) abort = membership_->onlyLostRemain(monitor_->atGoal());
    const std::string reason = abort ? abort->reason : stopReasonName(monitor_->stopReason());
    publishTick(step, true, reason);
    // Transient-local data dies with its writer: let the agents see the stop first.
    tickWriter_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));

    proto::RunResult result =
        io::makeResult({fleet_.mapName, fleet_.scenName, "dds"}, fleet_.world->params, *monitor_);
    if (fleet_.plan.guidance.used) *result.mutable_guidance() = io::toProto(fleet_.plan.guidance);
    result.set_wall_s(wall);
    result.set_step_ms_mean(step > 0 ? 1e3 * wall / static_cast<double>(step) : 0.0);
    result.set_processes(static_cast<std::int32_t>(membership_->blocks().size()));
    if (!options_.fault.empty()) result.set_fault(options_.fault);
    if (behaviourOf(fleet_.world->params.algorithm).fallback) {
      std::int64_t calls = 0, members = 0, failed = 0;
      double solveMs = 0.0;
      for (const auto& [first, c] : mapfCounts_) {
        calls += c[0];
        members += c[1];
        failed += c[2];
      }
      for (const auto& [first, ms] : mapfSolveMs_) solveMs += ms;
      result.set_mapf_calls(static_cast<std::int32_t>(calls));
      result.set_mapf_agents(static_cast<std::int32_t>(members));
      result.set_mapf_solve_ms(solveMs);
      result.set_mapf_failed(
          static_cast<std::int32_t>(failed + static_cast<std::int64_t>(timedOut_.size())));
    }
    result.set_startup_s(startupSeconds_);
    std::int64_t rejected = gate_ ? gate_->rejected() : 0, stale = gate_ ? gate_->stale() : 0;
    for (const auto& [first, counts] : samples_) {
      rejected += counts[0];
      stale += counts[1];
    }
    result.set_samples_rejected(rejected);
    result.set_samples_stale(stale);
    for (std::int32_t id : membership_->lost()) result.add_lost_agents(id);
    for (std::int32_t id : membership_->rejoined()) result.add_rejoined_agents(id);
    if (abort) {
      result.set_stop_reason(abort->reason);
      result.set_success(false);
      result.set_stop_detail(abort->detail);
    }
    const std::string line = io::toJson(result);
    std::cout << line << "\n" << std::flush;
    if (!options_.resultPath.empty()) io::writeTextFile(options_.resultPath, line + "\n");
    const int code = stop_ ? kExitInterrupted : aborted ? kExitRuntime : kExitOk;
    if (aborted) std::cerr << "corca-simhost: error: " << abort->detail << "\n";
    if (record_) record_.reset();  // flushed and closed before leaving
    if (dds::canLeaveNow(options_.process.bus.transport)) dds::leaveNow(code);
    return code;
  }

  SimHostOptions options_;
  const std::atomic<bool>& stop_;
  dds::Wakeup wakeup_;
  dds::Participant participant_;
  // With --security: ready notes and bundles only from the holder of their block's certificate.
  dds::SenderCheck senders_{options_.process.bus};
  fdds::DataReader* setupReader_ = nullptr;
  fdds::DataReader* readyReader_ = nullptr;
  fdds::DataReader* statesReader_ = nullptr;
  fdds::DataWriter* tickWriter_ = nullptr;
  fdds::DataWriter* readyWriter_ = nullptr;
  dds::Fleet fleet_;
  std::size_t agents_ = 0;
  std::optional<RunMonitor> monitor_;
  std::optional<AddressBook> book_;
  std::optional<RunMembership> membership_;           // from the moment everyone is ready
  std::vector<AgentState> states_;                    // latest state of every agent
  std::vector<HandshakeToken> handshakes_;            // the step's, under the handshake
  std::vector<std::optional<CorridorToken>> tokens_;  // and the token it sent with it
  std::vector<std::uint8_t> phases_;  // -MAPF: each agent's fallback phase, for the record
  std::map<std::int32_t, std::array<std::int64_t, 3>> mapfCounts_;  // per process, latest
  std::map<std::int32_t, double> mapfSolveMs_;
  std::optional<intake::SampleGate> gate_;
  std::map<std::int32_t, std::array<std::int64_t, 2>> samples_;  // per process: rejected, stale
  std::set<std::pair<std::int32_t, std::int64_t>> timedOut_;     // groups, each counted once
  std::optional<io::RecordWriter> record_;
  io::FrameEncoder encoder_;
  std::map<std::int64_t, std::map<std::int32_t, idl::StateBundle>> inbox_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> velocities_;
  dds::PeerEvents peers_;  // discovery's news, not yet fed
  // The latest bundle per block from a participant that does not host it (yet).
  std::map<std::int32_t, idl::StateBundle> strangers_;
  Clock::time_point processStart_ = Clock::now();
  double startupSeconds_ = 0.0;
};

}  // namespace

int runSimHost(const SimHostOptions& options, const std::atomic<bool>& stop) {
  SimHost host(options, stop);
  return host.run();
}

}  // namespace corca::simhost
