#include "simhost/sim_host.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/config/behaviour.h"
#include "common/engine/audience.h"
#include "common/engine/run_monitor.h"
#include "dds/convert.h"
#include "dds/fleet_setup.h"
#include "dds/process_main.h"
#include "dds/ready_roster.h"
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
using Prefix = eprosima::fastrtps::rtps::GuidPrefix_t;

using dds::idList;

struct Process {
  std::int32_t first = 0;
  std::int32_t count = 0;
  Prefix prefix;
  std::int32_t pid = 0;
  bool lost = false;
};

// A run ends early, not by the monitor's rules: a process vanished or stopped answering.
struct Abort {
  std::string reason;  // stop_reason
  std::string detail;
  std::vector<std::int32_t> lost;
};

class SimHost {
 public:
  SimHost(const SimHostOptions& options, const std::atomic<bool>& stop)
      : options_(options), stop_(stop), participant_(busOptions(options)) {
    setupReader_ = participant_.reader(dds::TopicKind::kSetup, wakeup_);
    readyReader_ = participant_.reader(dds::TopicKind::kReady, wakeup_);
    statesReader_ = participant_.reader(dds::TopicKind::kStates, wakeup_);
    tickWriter_ = participant_.writer(dds::TopicKind::kTick);
    readyWriter_ = participant_.writer(dds::TopicKind::kReady);
    participant_.onPeerChange([this](const Prefix& prefix, bool gone) {
      {
        std::lock_guard lock(lostMutex_);
        if (gone)
          goneSince_.emplace(prefix, Clock::now());
        else
          goneSince_.erase(prefix);
      }
      wakeup_.notify();
    });
  }

  int run() {
    const auto& flags = options_.process;
    fleet_ = dds::awaitSetup(setupReader_, wakeup_, flags.bus.domain, flags.waitSeconds, stop_);
    const Params& params = fleet_.world->params;
    agents_ = fleet_.tasks.size();
    std::vector<Vec2> goals;
    for (const AgentTask& t : fleet_.tasks) goals.push_back(t.goal);
    monitor_.emplace(fleet_.world->grid, params, goals);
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
    spdlog::info("{} agents in {} processes; stepping", agents_, processes_.size());

    std::optional<Abort> abort = collect(0);
    if (!abort && !options_.recordPath.empty()) {
      record_.emplace(options_.recordPath,
                      io::recordHeader(fleet_.mapName, fleet_.scenName, *fleet_.world, fleet_.tasks,
                                       fleet_.plan, options_.recordEvery));
      recordFrame(0);
    }
    const auto start = Clock::now();
    startupSeconds_ = std::chrono::duration<double>(start - processStart_).count();
    std::int64_t step = 0;
    while (!abort && !monitor_->finished() && !stop_) {
      if (options_.realtime) {
        std::this_thread::sleep_until(
            start +
            std::chrono::duration<double>(static_cast<double>(step) * params.dt / options_.speed));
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
      if (options_.tolerateLoss && allLiveArrived()) break;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    return finish(step, wall, abort);
  }

 private:
  static dds::BusOptions busOptions(const SimHostOptions& o) {
    dds::BusOptions b = o.process.bus;
    b.name = "corca-simhost";
    return b;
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
        throw std::runtime_error(dds::idList(roster.missing()) +
                                 " never reported ready on DDS domain " +
                                 std::to_string(options_.process.bus.domain));
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    for (const dds::HostedBlock& b : roster.blocks())
      processes_.push_back(Process{b.first, b.count, b.prefix, b.pid, false});
  }

  // Marks as lost the processes among `late` (their bundle of this step is missing) whose
  // participant has been gone for half a lease without coming back: under load a live
  // participant can miss its lease and be rediscovered at its next announcement, and one whose
  // bundles still arrive is alive whatever discovery says. Returns an abort unless losses are
  // tolerated.
  std::optional<Abort> checkLosses(const std::vector<std::size_t>& late) {
    const auto settle = std::chrono::duration<double>(options_.process.bus.leaseSeconds / 2.0);
    std::vector<std::int32_t> lostNow;
    {
      std::lock_guard lock(lostMutex_);
      for (std::size_t index : late) {
        Process& p = processes_[index];
        const auto gone = goneSince_.find(p.prefix);
        if (p.lost || gone == goneSince_.end() || Clock::now() - gone->second < settle) continue;
        p.lost = true;
        for (std::int32_t id = p.first; id < p.first + p.count; ++id) lostNow.push_back(id);
      }
    }
    if (lostNow.empty()) return std::nullopt;
    std::sort(lostNow.begin(), lostNow.end());
    lost_.insert(lost_.end(), lostNow.begin(), lostNow.end());
    std::sort(lost_.begin(), lost_.end());
    spdlog::warn("lost {} (no news for {} s)", idList(lostNow), options_.process.bus.leaseSeconds);
    if (options_.tolerateLoss) return std::nullopt;
    return Abort{"agent_lost", idList(lostNow) + " vanished (DDS lease expired)", lost_};
  }

  // Waits for the bundle of `step` from every live process.
  std::optional<Abort> collect(std::int64_t step) {
    const auto deadline =
        Clock::now() + std::chrono::duration<double>(options_.process.waitSeconds);
    std::uint64_t seen = wakeup_.count();
    for (;;) {
      for (auto& [bundle, info] : dds::takeAll<idl::StateBundle>(statesReader_)) {
        if (bundle.step() < step) continue;
        const Process* p = processOf(bundle.first_agent());
        if (!p) continue;
        const Prefix from = dds::writerPrefix(info);
        if (p->prefix == from)
          inbox_[bundle.step()][bundle.first_agent()] = std::move(bundle);
        else
          strangers_[bundle.first_agent()] = {from, std::move(bundle)};
      }
      admitRestarts(step);
      auto& got = inbox_[step];
      std::vector<std::size_t> late;
      for (std::size_t i = 0; i < processes_.size(); ++i)
        if (!processes_[i].lost && !got.count(processes_[i].first)) late.push_back(i);
      if (auto abort = checkLosses(late)) return abort;
      std::vector<std::int32_t> missing;
      for (const Process& p : processes_) {
        if (p.lost) {
          if (!got.count(p.first)) got[p.first] = ghostBundle(p, step);
          continue;
        }
        if (!got.count(p.first))
          for (std::int32_t id = p.first; id < p.first + p.count; ++id) missing.push_back(id);
      }
      if (missing.empty()) break;
      if (stop_) return Abort{"interrupted", "the sim host was stopped", lost_};
      if (Clock::now() > deadline)
        return Abort{"agent_timeout",
                     idList(missing) + " sent no state for step " + std::to_string(step) +
                         " within " + fmt::format("{:g}", options_.process.waitSeconds) + " s",
                     lost_};
      seen = wakeup_.waitAfter(seen, std::chrono::milliseconds(50));
    }
    tokens_.assign(agents_, std::nullopt);
    for (auto& [first, bundle] : inbox_[step]) {
      for (const idl::AgentState& s : bundle.states()) {
        if (s.id() < 0 || static_cast<std::size_t>(s.id()) >= agents_) continue;
        states_[static_cast<std::size_t>(s.id())] = dds::fromIdl(s);
        phases_[static_cast<std::size_t>(s.id())] = s.fallback_phase();
      }
      mapfCounts_[first] = {bundle.mapf_calls(), bundle.mapf_agents(),
                            bundle.mapf_solve_failures()};
      mapfSolveMs_[first] = bundle.mapf_solve_ms();
      for (const idl::GroupKey& k : bundle.mapf_timed_out())
        timedOut_.emplace(k.initiator(), k.request_step());
      for (const idl::CorridorToken& t : bundle.tokens())
        if (t.agent() >= 0 && static_cast<std::size_t>(t.agent()) < agents_)
          tokens_[static_cast<std::size_t>(t.agent())] = dds::fromIdl(t);
    }
    countConflicts(inbox_[step]);
    return std::nullopt;
  }

  // The process hosting the block that starts at `first` (processes_ is sorted by first).
  Process* processOf(std::int32_t first) {
    const auto at = std::lower_bound(processes_.begin(), processes_.end(), first,
                                     [](const Process& p, std::int32_t f) { return p.first < f; });
    return at != processes_.end() && at->first == first ? &*at : nullptr;
  }

  // A process restarted mid-run (its ready note comes from a new participant) takes over its
  // block once the one it replaces is gone: lost, or its participant gone from discovery. Until
  // then it may be a duplicate, and the ticks keep naming the old one. Taken back at step k > 0,
  // it has none of step k's bundles, so its agents stand still for that step (a ghost bundle)
  // and it steps with everyone from the tick of step k on; at step 0 its own first bundle counts.
  void admitRestarts(std::int64_t step) {
    for (auto& [note, info] : dds::takeAll<idl::Ready>(readyReader_)) {
      if (note.first_agent() < 0) continue;
      const Process* p = processOf(note.first_agent());
      const std::string who = dds::blockName(note.first_agent(), note.agent_count()) + " (pid " +
                              std::to_string(note.pid()) + ")";
      if (note.run_id() != fleet_.runId || !p || p->count != note.agent_count()) {
        spdlog::warn("ignoring {}: not a process of run {}", who, fleet_.runId);
        continue;
      }
      const Prefix from = dds::writerPrefix(info);
      if (p->prefix == from) continue;  // its note again
      spdlog::info("{} announced itself: a restart, or a duplicate", who);
      restarts_[note.first_agent()] = {from, note.pid()};
    }
    for (auto it = restarts_.begin(); it != restarts_.end();) {
      Process& p = *processOf(it->first);
      bool replaced = p.lost;
      {
        std::lock_guard lock(lostMutex_);
        replaced = replaced || goneSince_.count(p.prefix) > 0;
      }
      if (!replaced) {
        ++it;
        continue;
      }
      p.prefix = it->second.first;
      p.pid = it->second.second;
      std::vector<std::int32_t> ids;
      for (std::int32_t id = p.first; id < p.first + p.count; ++id) ids.push_back(id);
      if (p.lost) {
        p.lost = false;
        std::erase_if(lost_,
                      [&](std::int32_t id) { return id >= p.first && id < p.first + p.count; });
      }
      rejoined_.insert(rejoined_.end(), ids.begin(), ids.end());
      spdlog::warn("{} back (pid {}) at step {}", idList(ids), p.pid, step);
      // A bundle of this step already there (the old process's last, or a ghost for a lost one)
      // has been delivered to the others and stands.
      auto& got = inbox_[step];
      if (!got.count(p.first)) {
        const auto early = strangers_.find(p.first);
        if (early != strangers_.end() && early->second.first == p.prefix &&
            early->second.second.step() == step)
          got[p.first] = std::move(early->second.second);
        else if (step > 0)
          got[p.first] = ghostBundle(p, step);
      }
      strangers_.erase(p.first);
      it = restarts_.erase(it);
    }
  }

  // A lost process's agents stand where they were last seen, so the others keep stepping.
  idl::StateBundle ghostBundle(const Process& p, std::int64_t step) {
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
    for (const Process& q : processes_)
      if (!q.lost && audience.intersects(q.first, q.count))
        participant_.inboxWriter(q.first)->write(&b);
    return b;
  }

  // The protocol's guarantee, checked across processes: never both directions inside.
  void countConflicts(const std::map<std::int32_t, idl::StateBundle>& bundles) {
    std::map<std::int32_t, int> inside;  // corridor -> direction bits
    for (const auto& [first, bundle] : bundles)
      for (const idl::CorridorToken& t : bundle.tokens())
        if (t.status() == static_cast<std::uint8_t>(TokenStatus::kEntered))
          inside[t.corridor()] |= 1 << (t.direction() & 1);
    for (const auto& [corridor, bits] : inside) {
      if (bits == 3) {
        ++corridorConflicts_;
        spdlog::error("corridor {} entered from both sides", corridor);
      }
    }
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
      for (const Process& p : processes_) {
        if (p.lost) continue;
        std::int32_t due = 0;
        for (const auto& [first, bundle] : inbox_[step])
          if (AgentSet::fromWords(bundle.audience()).intersects(p.first, p.count)) ++due;
        tick.process_first().push_back(p.first);
        tick.process_count().push_back(p.count);
        tick.bundles_due().push_back(due);
        tick.process_guid().insert(tick.process_guid().end(), p.prefix.value,
                                   p.prefix.value + p.prefix.size);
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

  bool allLiveArrived() const {
    if (lost_.empty()) return false;
    const auto& atGoal = monitor_->atGoal();
    for (std::size_t i = 0; i < agents_; ++i)
      if (!atGoal[i] && !std::binary_search(lost_.begin(), lost_.end(), i)) return false;
    return true;
  }

  int finish(std::int64_t step, double wall, const std::optional<Abort>& abort) {
    std::string reason = abort ? abort->reason : stopReasonName(monitor_->stopReason());
    if (!abort && options_.tolerateLoss && !lost_.empty() && allLiveArrived())
      reason = "arrived_except_lost";
    publishTick(step, true, reason);
    // Transient-local data dies with its writer: let the agents see the stop first.
    tickWriter_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));

    proto::RunResult result =
        io::makeResult({fleet_.mapName, fleet_.scenName, "dds"}, fleet_.world->params, *monitor_);
    if (fleet_.plan.guidance.used) *result.mutable_guidance() = io::toProto(fleet_.plan.guidance);
    result.set_wall_s(wall);
    result.set_step_ms_mean(step > 0 ? 1e3 * wall / static_cast<double>(step) : 0.0);
    result.set_processes(static_cast<std::int32_t>(processes_.size()));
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
    result.set_corridor_conflicts(corridorConflicts_);
    for (std::int32_t id : lost_) result.add_lost_agents(id);
    std::sort(rejoined_.begin(), rejoined_.end());
    for (std::int32_t id : rejoined_) result.add_rejoined_agents(id);
    if (abort || reason == "arrived_except_lost") {
      result.set_stop_reason(reason);
      result.set_success(false);
      result.set_stop_detail(abort ? abort->detail : idList(lost_) + " lost; the rest arrived");
    }
    const std::string line = io::toJson(result);
    std::cout << line << "\n" << std::flush;
    if (!options_.resultPath.empty()) io::writeTextFile(options_.resultPath, line + "\n");
    const int code = abort ? kExitRuntime : kExitOk;
    if (abort) std::cerr << "corca-simhost: error: " << abort->detail << "\n";
    if (record_) record_.reset();  // flushed and closed before leaving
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
  std::optional<RunMonitor> monitor_;
  std::optional<AddressBook> book_;
  std::vector<Process> processes_;
  std::vector<AgentState> states_;                    // latest state of every agent
  std::vector<std::optional<CorridorToken>> tokens_;  // and the token it sent with it
  std::vector<std::uint8_t> phases_;  // -MAPF: each agent's fallback phase, for the record
  std::map<std::int32_t, std::array<std::int64_t, 3>> mapfCounts_;  // per process, latest
  std::map<std::int32_t, double> mapfSolveMs_;
  std::set<std::pair<std::int32_t, std::int64_t>> timedOut_;  // groups, each counted once
  std::optional<io::RecordWriter> record_;
  io::FrameEncoder encoder_;
  std::map<std::int64_t, std::map<std::int32_t, idl::StateBundle>> inbox_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> velocities_;
  std::mutex lostMutex_;
  std::map<Prefix, Clock::time_point> goneSince_;  // participants gone and not back
  std::vector<std::int32_t> lost_;
  std::vector<std::int32_t> rejoined_;  // once per restart of their process
  // Restarted processes waiting to take over their block: first agent -> participant, pid.
  std::map<std::int32_t, std::pair<Prefix, std::int32_t>> restarts_;
  // The latest bundle per block from a participant that does not host it (yet).
  std::map<std::int32_t, std::pair<Prefix, idl::StateBundle>> strangers_;
  std::int32_t corridorConflicts_ = 0;
  Clock::time_point processStart_ = Clock::now();
  double startupSeconds_ = 0.0;
};

}  // namespace

int runSimHost(const SimHostOptions& options, const std::atomic<bool>& stop) {
  SimHost host(options, stop);
  return host.run();
}

}  // namespace corca::simhost
