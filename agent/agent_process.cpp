#include "agent/agent_process.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>

#include "common/engine/agent_block.h"
#include "common/engine/audience.h"
#include "common/intake/sample_gate.h"
#include "common/membership/tick_follower.h"
#include "common/membership/wall_membership.h"
#include "dds/convert.h"
#include "dds/fleet_setup.h"
#include "dds/process_main.h"
#include "dds/ready_roster.h"
#include "dds/security.h"
#include "dds/security_names.h"
#include "dds/setup_cache.h"
#include "dds/take.h"

namespace corca::agent {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

using dds::blockName;
using membership::TickFollower;
using membership::TickView;

// What the membership protocol reads of a tick: the layout, not the positions.
TickView viewOf(const idl::Tick& tick) {
  TickView view{tick.step(), tick.stop(), tick.process_first(), {}, tick.bundles_due()};
  const auto& guids = tick.process_guid();
  for (std::size_t at = 0; at + 12 <= guids.size(); at += 12) {
    membership::PeerId peer;
    std::copy(guids.begin() + static_cast<std::ptrdiff_t>(at),
              guids.begin() + static_cast<std::ptrdiff_t>(at + 12), peer.begin());
    view.hosts.push_back(peer);
  }
  return view;
}

class AgentProcess {
 public:
  AgentProcess(const AgentOptions& options, const std::atomic<bool>& stop)
      : options_(options),
        stop_(stop),
        participant_(busOptions(options)),
        follower_(options.first, options.count, dds::peerOf(participant_.prefix()),
                  options.process.bus.domain, options.process.waitSeconds) {
    setupReader_ = participant_.reader(dds::TopicKind::kSetup, wakeup_);
    tickReader_ = participant_.reader(dds::TopicKind::kTick, wakeup_);
    readyWriter_ = participant_.writer(dds::TopicKind::kReady);
    statesWriter_ = participant_.writer(dds::TopicKind::kStates);
  }

  int run() {
    obtainSetup();
    const auto agents = static_cast<std::int32_t>(fleet_.tasks.size());
    if (options_.first + options_.count > agents)
      throw std::runtime_error(membership::notInPlanText(options_.first, options_.count, agents));
    inboxReader_ = participant_.inboxReader(options_.first, wakeup_);
    block_.emplace(fleet_.world, fleet_.tasks, fleet_.plan, options_.first, options_.count);
    block_->setSolveObserver(&solveTimer_);
    book_.emplace(fleet_.world->params, fleet_.plan);
    bus_.emplace(busFor(*fleet_.world));
    const double fastest = fastestSpeed(fleet_.plan.bodies, fleet_.world->params);
    bus_->setFaults(options_.faults, fleet_.world->params.dt, fastest);
    gate_.emplace(intake::boundsOf(fleet_.world->grid, fastest), fleet_.tasks.size());

    idl::Ready ready;
    ready.first_agent(options_.first);
    ready.agent_count(options_.count);
    ready.run_id(fleet_.runId);
    ready.pid(static_cast<std::int32_t>(::getpid()));
    readyWriter_->write(&ready);
    spdlog::info("{}: ready for run {}", blockName(options_.first, options_.count), fleet_.runId);

    // Everyone starts where the plan says, so the initial states are addressed like any other,
    // with the starts as the positions one step before.
    for (const AgentTask& t : fleet_.tasks) lastPositions_.push_back(t.start);
    std::optional<idl::StateBundle> initial = bundleOf(0, addressed());
    toSimHost(*initial);
    for (std::int64_t step = 0;; ++step) {
      const std::optional<idl::Tick> tick = initial ? awaitFirstTick() : awaitTick(step);
      if (!tick) return kExitInterrupted;
      if (tick->stop()) {
        spdlog::info("{}: run over at step {} ({})", blockName(options_.first, options_.count),
                     tick->step(), tick->stop_reason());
        if (dds::canLeaveNow(options_.process.bus.transport)) dds::leaveNow(0);
        return 0;
      }
      if (initial && tick->step() > 0) {
        rejoin(*tick);
        initial.reset();
        step = tick->step();
        continue;
      }
      if (initial) {
        // Where the other processes listen is known from the first tick on.
        toPeers(*initial, *tick);
        initial.reset();
      }
      if (!gatherBundles(*tick)) return kExitInterrupted;
      noteLosses(*tick);
      advance(step);
      readPositions(*tick);
      const idl::StateBundle next = bundleOf(step + 1, addressed());
      toSimHost(next);
      toPeers(next, *tick);
    }
  }

 private:
  static dds::BusOptions busOptions(const AgentOptions& o) {
    dds::BusOptions b = o.process.bus;
    b.name = "corca-agent " + blockName(o.first, o.count);
    if (!b.security.empty())
      b.securityPartition = dds::security::agentIdentity(o.first, o.count).partition();
    return b;
  }

  // From the setup cache when it is there, else from the coordinator (then kept in the cache).
  void obtainSetup() {
    fleet_ = dds::obtainFleet(setupReader_, wakeup_, options_.process, options_.setupCache, stop_,
                              blockName(options_.first, options_.count));
  }

  // The first tick meant for this process: the run's first (step 0), or, for a process that
  // was restarted mid-run, the first that lists it as its block's host again. Until the sim
  // host takes it back, ticks name the process it replaces (or none, once that one is lost).
  std::optional<idl::Tick> awaitFirstTick() {
    follower_.beginWait(now());
    std::uint64_t seen = wakeup_.count();
    while (!stop_) {
      for (auto& [tick, info] : dds::takeAll<idl::Tick>(tickReader_))
        if (follower_.startsAt(viewOf(tick))) return tick;
      if (auto refusal = follower_.firstTickOverdue(now())) throw std::runtime_error(*refusal);
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }

  // Restarted mid-run and taken back at `tick`: the agents stand where the fleet last saw them
  // for this one step (this process has none of the step's bundles), then go on as usual.
  void rejoin(const idl::Tick& tick) {
    readPositions(tick);
    block_->resume(lastPositions_);
    // Its handshakes start above whatever its earlier run published (token_handshake.h).
    block_->restartHandshakes(static_cast<std::uint32_t>(tick.step()));
    spdlog::warn("{}: rejoined the run at step {}", blockName(options_.first, options_.count),
                 tick.step());
    const idl::StateBundle next = bundleOf(tick.step() + 1, addressed());
    toSimHost(next);
    toPeers(next, tick);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(blockName(options_.first, options_.count) + ": " + what);
  }

  // The tick for `step`; nullopt when interrupted.
  std::optional<idl::Tick> awaitTick(std::int64_t step) {
    follower_.beginWait(now());
    std::uint64_t seen = wakeup_.count();
    while (!stop_) {
      for (auto& [tick, info] : dds::takeAll<idl::Tick>(tickReader_)) {
        const TickView view = viewOf(tick);
        switch (follower_.next(view, step)) {
          case TickFollower::Next::kTake:
            return tick;
          case TickFollower::Next::kAhead:
            throw std::runtime_error(follower_.aheadText(view, step));
          case TickFollower::Next::kSkip:
            break;
        }
      }
      fdds::SubscriptionMatchedStatus matched;
      tickReader_->get_subscription_matched_status(matched);
      if (auto refusal = follower_.tickOverdue(now(), step, matched.current_count > 0))
        throw std::runtime_error(*refusal);
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }

  // Seconds since the process started: the membership protocol's clock.
  membership::Time now() const {
    return std::chrono::duration<double>(Clock::now() - processStart_).count();
  }

  // Waits until every bundle of the tick's step addressed to this block has arrived.
  bool gatherBundles(const idl::Tick& tick) {
    const TickView view = viewOf(tick);
    const TickFollower::Due expected = follower_.due(view);
    if (expected.refusal) throw std::runtime_error(*expected.refusal);
    for (const membership::HostedBlock& b : dds::layoutOf(tick)) blocks_[b.first] = b.count;
    const std::int32_t due = expected.count;
    follower_.beginWait(now());
    std::uint64_t seen = wakeup_.count();
    auto& arrived = pending_[tick.step()];
    while (!stop_) {
      for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(inboxReader_)) {
        if (!senders_.speaksFor(dds::writerPrefix(info), bundle.first_agent(),
                                blockSize(tick, bundle.first_agent())))
          continue;
        if (!fromItsHost(view, bundle.first_agent(), info)) {
          if (bundle.step() >= tick.step() && impostors_++ == 0)
            spdlog::warn(
                "{}: dropping a bundle under the key of agent {} from a participant the "
                "tick does not name as its host (further ones counted)",
                blockName(options_.first, options_.count), bundle.first_agent());
          continue;
        }
        if (bundle.step() >= tick.step()) pending_[bundle.step()].push_back(std::move(bundle));
      }
      // One bundle per sending block counts: a stranger's, or a second one under a block's key,
      // must not complete the step before the real ones are in.
      std::set<std::int32_t> senders;
      for (const idl::StateBundle& b : arrived)
        if (couldBeABlock(b.first_agent())) senders.insert(b.first_agent());
      if (static_cast<std::int32_t>(senders.size()) >= due) return true;
      if (auto refusal = follower_.bundlesOverdue(now(), tick.step(), senders.size(), due))
        throw std::runtime_error(*refusal);
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    return false;
  }

  void advance(std::int64_t step) {
    LocalBus& bus = *bus_;
    block_->publishTo(bus, step);
    std::set<std::int32_t> heard;
    std::map<std::int32_t, AgentState> stills;
    for (const idl::StateBundle& b : pending_[step]) {
      for (const idl::AgentState& s : b.states()) {
        if (const auto state = admitted(s, b.first_agent(), stills)) {
          bus.publish(*state);
          heard.insert(state->id);
        }
      }
      for (const idl::CorridorToken& t : b.tokens()) bus.publish(dds::fromIdl(t));
      for (const idl::HandshakeToken& t : b.handshakes())
        if (auto token = dds::fromIdl(t)) bus.publish(std::move(*token));
      FallbackOutbox fallback = dds::fallbackOf(b);
      bus.publish(fallback);
    }
    // A real neighbour whose every state this step was broken stands where it was last
    // credibly seen, as the sim host stands a lost process's robots; one that also sent a good
    // state is not doubled.
    for (const auto& [id, still] : stills)
      if (heard.count(id) == 0) bus.publish(still);
    pending_.erase(pending_.begin(), pending_.upper_bound(step));
    bus.advance();
    block_->step(step, bus);
  }

  // A bundle under the key of a block the tick lists must come from the participant the tick
  // names as that block's host: anyone can write on the inbox topics, and one bundle too many
  // under a real key would complete the step before the real one is in. A block the tick does not
  // list is lost: its ghost bundles come from the sim host, judged by the sample gate alone.
  bool fromItsHost(const TickView& view, std::int32_t first,
                   const eprosima::fastdds::dds::SampleInfo& info) const {
    for (std::size_t p = 0; p < view.firsts.size(); ++p) {
      if (view.firsts[p] != first) continue;
      if (p >= view.hosts.size()) return true;  // a tick without hosts names none
      return view.hosts[p] == dds::peerOf(dds::writerPrefix(info));
    }
    return true;
  }

  // Whether a bundle's key can be a block's first agent: one the ticks announced, or (a ghost of
  // a block lost before this process joined) an agent of the fleet inside no announced block.
  bool couldBeABlock(std::int32_t first) const {
    if (blocks_.count(first) > 0) return true;
    if (first < 0 || static_cast<std::size_t>(first) >= fleet_.tasks.size()) return false;
    auto next = blocks_.upper_bound(first);
    if (next == blocks_.begin()) return true;
    --next;
    return first >= next->first + next->second;
  }

  // A neighbour's state as the gate lets it through; a rejected one is logged once per sender,
  // and one of an agent of the block it came from leaves that agent's last accepted state, at
  // rest, in `stills`.
  std::optional<AgentState> admitted(const idl::AgentState& raw, std::int32_t senderFirst,
                                     std::map<std::int32_t, AgentState>& stills) {
    const AgentState s = dds::fromIdl(raw);
    const auto block = blocks_.find(senderFirst);
    const intake::SenderBlock sender{senderFirst, block == blocks_.end() ? 0 : block->second};
    const intake::GateAnswer answer =
        gate_->admit(s, static_cast<double>(s.step) * fleet_.world->params.dt, sender);
    if (answer.admission == intake::Admission::kAccepted) {
      lastAccepted_[s.id] = s;
      return s;
    }
    if (answer.firstFromSender)
      spdlog::warn("{}: dropping a state from the process of agent {}: {} (further ones counted)",
                   blockName(options_.first, options_.count), senderFirst, answer.reason);
    const auto last = lastAccepted_.find(s.id);
    if (answer.admission == intake::Admission::kStale || last == lastAccepted_.end() ||
        s.id < sender.first || s.id >= sender.first + sender.count)
      return std::nullopt;
    AgentState still = last->second;
    still.step = s.step;
    still.velocity = Vec2::Zero();
    still.preferredVelocity = Vec2::Zero();
    stills[s.id] = still;
    return std::nullopt;
  }

  // The lock-step membership's loss verdicts, for the corridor handshake: an agent no live
  // process hosts in the tick is lost (its process is gone and the sim host stands its robot
  // still), which drops its claims and the acknowledgements asked of it (token_handshake.h).
  // Final: a restarted process's agents are not taken back into the others' groups.
  void noteLosses(const idl::Tick& tick) {
    if (!block_->handshaking()) return;
    if (lost_.empty()) lost_.assign(fleet_.tasks.size(), false);
    for (std::int32_t id : membership::agentsOutside(fleet_.tasks.size(), dds::layoutOf(tick))) {
      if (lost_[static_cast<std::size_t>(id)]) continue;
      lost_[static_cast<std::size_t>(id)] = true;
      block_->memberLost(id);
      spdlog::warn("{}: agent {} lost at step {}: its corridor claims no longer hold",
                   blockName(options_.first, options_.count), id, tick.step());
    }
  }

  void readPositions(const idl::Tick& tick) {
    lastPositions_.clear();
    const auto& p = tick.positions();
    for (std::size_t i = 0; i + 1 < p.size(); i += 2) lastPositions_.emplace_back(p[i], p[i + 1]);
  }

  // Who must hear the block's current states and tokens (common/engine/audience.h).
  AgentSet addressed() const {
    AgentSet audience(fleet_.tasks.size());
    const auto& decisions = block_->lastDecisions();
    for (std::size_t i = 0; i < block_->size(); ++i) {
      const CorridorToken* token = decisions[i].token ? &*decisions[i].token : nullptr;
      book_->address(block_->positions()[i], token, lastPositions_, audience);
      AddressBook::addRecipients(decisions[i].fallback, audience);
    }
    // Under faults every state reaches every agent, whose fate then decides (faulty_delivery.h):
    // the network knows no ranges.
    if (bus_->faults())
      for (std::size_t j = 0; j < fleet_.tasks.size(); ++j)
        audience.insert(static_cast<std::int32_t>(j));
    // A handshake token goes to the whole group of its corridor.
    for (const HandshakeToken& t : block_->handshakeTokens())
      for (const std::int32_t user : book_->corridorUsers(t.corridor)) audience.insert(user);
    // The block's own agents hear each other inside the process.
    audience.erase(options_.first, options_.count);
    return audience;
  }

  idl::StateBundle bundleOf(std::int64_t step, const AgentSet& audience) const {
    idl::StateBundle bundle;
    bundle.first_agent(options_.first);
    bundle.step(step);
    bundle.audience(audience.words());
    const auto& decisions = block_->lastDecisions();
    const std::vector<AgentState> states = block_->states(step);
    for (std::size_t i = 0; i < states.size(); ++i)
      bundle.states().push_back(
          dds::toIdl(states[i], static_cast<std::uint8_t>(decisions[i].fallbackPhase)));
    for (const CorridorToken& t : block_->tokens()) bundle.tokens().push_back(dds::toIdl(t, step));
    for (const HandshakeToken& t : block_->handshakeTokens())
      bundle.handshakes().push_back(dds::toIdl(t));
    for (const Decision& d : decisions) dds::addToBundle(d.fallback, bundle);
    const FallbackStats stats = block_->fallbackStats();
    bundle.mapf_calls(stats.calls);
    bundle.mapf_agents(stats.agents);
    bundle.mapf_solve_failures(stats.failed -
                               static_cast<std::int64_t>(block_->timedOutGroups().size()));
    bundle.mapf_solve_ms(1e3 * solveTimer_.seconds);
    bundle.samples_rejected((gate_ ? gate_->rejected() : 0) + impostors_);
    bundle.samples_stale(gate_ ? gate_->stale() : 0);
    for (const auto& [initiator, requestStep] : block_->timedOutGroups())
      bundle.mapf_timed_out().push_back(dds::toIdl(FallbackGroupKey{initiator, requestStep}));
    return bundle;
  }

  void write(fdds::DataWriter* writer, idl::StateBundle bundle) {
    if (writer->write(&bundle, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown) !=
        ReturnCode_t::RETCODE_OK)
      fail("cannot publish the states of step " + std::to_string(bundle.step()));
  }

  void toSimHost(const idl::StateBundle& bundle) { write(statesWriter_, bundle); }

  // How many agents the tick's layout gives the block starting at `first` (0: none).
  static std::int32_t blockSize(const idl::Tick& tick, std::int32_t first) {
    const auto& firsts = tick.process_first();
    for (std::size_t p = 0; p < firsts.size() && p < tick.process_count().size(); ++p)
      if (firsts[p] == first) return tick.process_count()[p];
    return 0;
  }

  // Into the inbox of every process that hosts one of the bundle's audience.
  void toPeers(const idl::StateBundle& bundle, const idl::Tick& tick) {
    const AgentSet audience = AgentSet::fromWords(bundle.audience());
    for (std::size_t p = 0; p < tick.process_first().size(); ++p) {
      const std::int32_t first = tick.process_first()[p];
      if (first != options_.first && audience.intersects(first, tick.process_count()[p]))
        write(participant_.inboxWriter(first), bundle);
    }
  }

  AgentOptions options_;
  const std::atomic<bool>& stop_;
  dds::Wakeup wakeup_;
  dds::Participant participant_;
  // With --security: inbox bundles only from the holder of the certificate of their block.
  dds::SenderCheck senders_{options_.process.bus};
  TickFollower follower_;
  Clock::time_point processStart_ = Clock::now();
  fdds::DataReader* setupReader_ = nullptr;
  fdds::DataReader* tickReader_ = nullptr;
  fdds::DataReader* inboxReader_ = nullptr;
  fdds::DataWriter* readyWriter_ = nullptr;
  fdds::DataWriter* statesWriter_ = nullptr;
  dds::Fleet fleet_;
  std::optional<AgentBlock> block_;
  std::optional<AddressBook> book_;
  std::optional<LocalBus> bus_;
  std::map<std::int64_t, std::vector<idl::StateBundle>> pending_;
  std::vector<Vec2> lastPositions_;
  std::vector<bool> lost_;  // agents the membership has declared lost (noteLosses)
  std::optional<intake::SampleGate> gate_;
  // Every block any tick has announced, first agent -> count: a lost block's ghost bundles still
  // speak for it.
  std::map<std::int32_t, std::int32_t> blocks_;
  std::map<std::int32_t, AgentState> lastAccepted_;
  std::int64_t impostors_ = 0;  // bundles under a listed block's key from another participant
  // Wall clock around the block's -MAPF solves (the core reads no clock).
  struct SolveTimer : SolveObserver {
    void solveStarted(std::size_t) override { start = Clock::now(); }
    void solveFinished(std::size_t) override {
      seconds += std::chrono::duration<double>(Clock::now() - start).count();
    }
    Clock::time_point start;
    double seconds = 0.0;
  } solveTimer_;
};

}  // namespace

int runAgentProcess(const AgentOptions& options, const std::atomic<bool>& stop) {
  AgentProcess process(options, stop);
  return process.run();
}

}  // namespace corca::agent
