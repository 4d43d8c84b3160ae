#include "common/membership/roster.h"

#include <algorithm>

#include "common/membership/id_list.h"

namespace corca::membership {

Roster::Roster(std::size_t agents, std::string runId)
    : runId_(std::move(runId)), owner_(agents, -1) {}

std::optional<std::string> Roster::add(const ReadyNote& note, const PeerId& from) {
  const std::string who = note.first < 0 ? "a sim host" : blockName(note.first, note.count);
  const std::string pid = " (pid " + std::to_string(note.pid) + ")";
  if (note.runId != runId_)
    return who + pid + " belongs to run " + note.runId + ", not " + runId_ +
           ": another run shares this DDS domain";
  if (note.first < 0) {
    if (simHostSeen_ && simHost_ != from) return "two sim hosts run on this DDS domain";
    simHostSeen_ = true;
    simHost_ = from;
    return std::nullopt;
  }
  if (note.count <= 0 ||
      static_cast<std::size_t>(note.first) + static_cast<std::size_t>(note.count) > owner_.size())
    return who + pid + " is not in the plan of " + std::to_string(owner_.size()) + " agents";
  for (const HostedBlock& b : blocks_)
    if (b.host == from && b.first == note.first) return std::nullopt;  // the same note again
  for (std::int32_t id = note.first; id < note.first + note.count; ++id) {
    const int o = owner_[static_cast<std::size_t>(id)];
    if (o >= 0)
      return "agent " + std::to_string(id) + " is hosted twice (pids " +
             std::to_string(blocks_[static_cast<std::size_t>(o)].pid) + " and " +
             std::to_string(note.pid) + ")";
  }
  for (std::int32_t id = note.first; id < note.first + note.count; ++id)
    owner_[static_cast<std::size_t>(id)] = static_cast<int>(blocks_.size());
  blocks_.push_back({note.first, note.count, note.pid, from});
  covered_ += static_cast<std::size_t>(note.count);
  return std::nullopt;
}

std::vector<std::int32_t> Roster::missing() const {
  std::vector<std::int32_t> ids;
  for (std::size_t id = 0; id < owner_.size(); ++id)
    if (owner_[id] < 0) ids.push_back(static_cast<std::int32_t>(id));
  return ids;
}

std::vector<HostedBlock> Roster::blocks() const {
  std::vector<HostedBlock> sorted = blocks_;
  std::sort(sorted.begin(), sorted.end(),
            [](const HostedBlock& a, const HostedBlock& b) { return a.first < b.first; });
  return sorted;
}

std::string neverReadyText(const std::vector<std::int32_t>& missing, int domain) {
  return idList(missing) + " never reported ready on DDS domain " + std::to_string(domain);
}

}  // namespace corca::membership
