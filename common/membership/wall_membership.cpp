#include "common/membership/wall_membership.h"

#include <algorithm>

namespace corca::membership {

WallMembership::WallMembership(std::vector<HostedBlock> blocks, Time settle) : settle_(settle) {
  for (HostedBlock& b : blocks) blocks_.push_back({b, false});
}

std::vector<std::int32_t> WallMembership::poll(Time now) {
  std::vector<std::int32_t> fresh;
  for (Entry& e : blocks_) {
    if (e.lost || !liveness_.goneFor(e.block.host, now, settle_)) continue;
    e.lost = true;
    for (std::int32_t id = e.block.first; id < e.block.first + e.block.count; ++id)
      fresh.push_back(id);
  }
  std::sort(fresh.begin(), fresh.end());
  std::vector<std::int32_t> all;
  std::merge(lost_.begin(), lost_.end(), fresh.begin(), fresh.end(), std::back_inserter(all));
  lost_ = std::move(all);
  return fresh;
}

bool WallMembership::isLost(std::int32_t agent) const {
  return std::binary_search(lost_.begin(), lost_.end(), agent);
}

std::vector<HostedBlock> WallMembership::live() const {
  std::vector<HostedBlock> out;
  for (const Entry& e : blocks_)
    if (!e.lost) out.push_back(e.block);
  return out;
}

bool WallMembership::onlyLostRemain(const std::vector<bool>& atGoal) const {
  if (lost_.empty()) return false;
  for (std::size_t i = 0; i < atGoal.size(); ++i)
    if (!atGoal[i] && !isLost(static_cast<std::int32_t>(i))) return false;
  return true;
}

std::vector<std::int32_t> agentsOutside(std::size_t agents,
                                        const std::vector<HostedBlock>& layout) {
  std::vector<bool> hosted(agents, false);
  for (const HostedBlock& b : layout)
    for (std::int32_t id = std::max(b.first, 0);
         id < b.first + b.count && static_cast<std::size_t>(id) < agents; ++id)
      hosted[static_cast<std::size_t>(id)] = true;
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < agents; ++i)
    if (!hosted[i]) out.push_back(static_cast<std::int32_t>(i));
  return out;
}

}  // namespace corca::membership
