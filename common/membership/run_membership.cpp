#include "common/membership/run_membership.h"

#include <algorithm>
#include <sstream>

#include "common/membership/id_list.h"
#include "common/membership/verdicts.h"

namespace corca::membership {

RunMembership::RunMembership(std::vector<HostedBlock> blocks, std::string runId, Timing timing,
                             bool tolerateLoss)
    : runId_(std::move(runId)), timing_(std::move(timing)), tolerateLoss_(tolerateLoss) {
  std::sort(blocks.begin(), blocks.end(),
            [](const HostedBlock& a, const HostedBlock& b) { return a.first < b.first; });
  for (const HostedBlock& b : blocks) blocks_.push_back(Block{b.first, b.count, b.host, b.pid});
}

Block* RunMembership::blockOf(std::int32_t first) {
  const auto at = std::lower_bound(blocks_.begin(), blocks_.end(), first,
                                   [](const Block& b, std::int32_t f) { return b.first < f; });
  return at != blocks_.end() && at->first == first ? &*at : nullptr;
}

RunMembership::Announcement RunMembership::announce(const ReadyNote& note, const PeerId& from) {
  if (note.first < 0) return Announcement::kRepeat;
  const Block* b = blockOf(note.first);
  if (note.runId != runId_ || !b || b->count != note.count) return Announcement::kForeign;
  if (b->host == from) return Announcement::kRepeat;
  restarts_[note.first] = {from, note.pid};
  return Announcement::kCandidate;
}

RunMembership::Fate RunMembership::bundleSeen(std::int32_t first, std::int64_t step,
                                              const PeerId& from) {
  if (step < step_) return Fate::kStale;
  const Block* b = blockOf(first);
  if (!b) return Fate::kUnknown;
  if (b->host == from) {
    received_[step].insert(first);
    return Fate::kHosted;
  }
  strangers_[first] = {from, step};
  return Fate::kStranger;
}

void RunMembership::beginStep(std::int64_t step, Time now) {
  step_ = step;
  deadline_ = now + timing_.wait;
  received_.erase(received_.begin(), received_.lower_bound(step));
}

bool RunMembership::received(std::int32_t first) const {
  const auto at = received_.find(step_);
  return at != received_.end() && at->second.count(first) > 0;
}

// A process restarted mid-run (its ready note comes from a new peer) takes over its block once
// the one it replaces is gone: lost, or its peer gone from discovery. Until then it may be a
// duplicate, and the ticks keep naming the old one. Taken back at step k > 0, it has none of
// step k's bundles, so its agents stand still for that step (a ghost bundle) and it steps with
// everyone from the tick of step k on; at step 0 its own first bundle counts. A bundle of this
// step already there (the old process's last, or a ghost for a lost one) has been delivered to
// the others and stands.
void RunMembership::admitRestarts(StepActions& actions) {
  for (auto it = restarts_.begin(); it != restarts_.end();) {
    Block& b = *blockOf(it->first);
    if (!b.lost && !liveness_.isGone(b.host)) {
      ++it;
      continue;
    }
    b.host = it->second.first;
    b.pid = it->second.second;
    if (b.lost) {
      b.lost = false;
      std::erase_if(lost_,
                    [&](std::int32_t id) { return id >= b.first && id < b.first + b.count; });
    }
    const std::vector<std::int32_t> ids = blockIds(b.first, b.count);
    rejoined_.insert(rejoined_.end(), ids.begin(), ids.end());
    actions.rejoined.push_back({ids, b.pid});
    if (!received(b.first)) {
      const auto early = strangers_.find(b.first);
      using Kind = StepActions::Fill::Kind;
      if (early != strangers_.end() && early->second.first == b.host &&
          early->second.second == step_) {
        actions.fills.push_back({b.first, Kind::kStranger});
        received_[step_].insert(b.first);
      } else if (step_ > 0) {
        actions.fills.push_back({b.first, Kind::kGhost});
        received_[step_].insert(b.first);
      }
    }
    strangers_.erase(b.first);
    it = restarts_.erase(it);
  }
}

// Marks as lost the blocks whose bundle of this step is missing and whose peer has been gone
// for `settle` without coming back: a live peer can miss its lease under load and be
// rediscovered at its next announcement, and one whose bundles still arrive is alive whatever
// discovery says.
void RunMembership::markLosses(StepActions& actions, Time now) {
  for (Block& b : blocks_) {
    if (b.lost || received(b.first) || !liveness_.goneFor(b.host, now, timing_.settle)) continue;
    b.lost = true;
    for (std::int32_t id : blockIds(b.first, b.count)) actions.lostNow.push_back(id);
  }
  if (actions.lostNow.empty()) return;
  std::sort(actions.lostNow.begin(), actions.lostNow.end());
  lost_.insert(lost_.end(), actions.lostNow.begin(), actions.lostNow.end());
  std::sort(lost_.begin(), lost_.end());
}

StepActions RunMembership::poll(Time now, bool interrupted) {
  StepActions actions;
  admitRestarts(actions);
  markLosses(actions, now);
  if (!actions.lostNow.empty() && !tolerateLoss_) {
    actions.abort = lostVerdict(actions.lostNow, lost_);
    return actions;
  }
  std::vector<std::int32_t> missing;
  for (const Block& b : blocks_) {
    if (received(b.first)) continue;
    if (b.lost) {
      actions.fills.push_back({b.first, StepActions::Fill::Kind::kGhost});
      received_[step_].insert(b.first);
    } else {
      for (std::int32_t id : blockIds(b.first, b.count)) missing.push_back(id);
    }
  }
  if (missing.empty())
    actions.complete = true;
  else if (interrupted)
    actions.abort = interruptedVerdict(lost_);
  else if (now > deadline_)
    actions.abort = timeoutVerdict(missing, step_, timing_, lost_);
  return actions;
}

std::vector<std::int32_t> RunMembership::rejoined() const {
  std::vector<std::int32_t> sorted = rejoined_;
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::optional<Verdict> RunMembership::onlyLostRemain(const std::vector<bool>& atGoal) const {
  if (!tolerateLoss_ || lost_.empty()) return std::nullopt;
  for (std::size_t i = 0; i < atGoal.size(); ++i)
    if (!atGoal[i] && !std::binary_search(lost_.begin(), lost_.end(), static_cast<std::int32_t>(i)))
      return std::nullopt;
  return arrivedExceptLostVerdict(lost_);
}

}  // namespace corca::membership
