#include "common/fallback/plan_progress.h"

#include <algorithm>

namespace corca {

PlanProgress::PlanProgress(const FallbackPlan& plan, std::size_t self)
    : path_(plan.paths[self].cells), before_(path_.size()) {
  for (std::size_t j = 0; j < plan.paths.size(); ++j) {
    if (j == self) continue;
    const std::size_t member = others_.size();
    others_.push_back(plan.paths[j].agent);
    othersReached_.push_back(-1);
    const std::vector<std::int32_t>& theirs = plan.paths[j].cells;
    // Entering own index t needs every earlier visit t' < t of the same cell by member j to be
    // over: j must have reached t' + 1. Only the latest such visit matters.
    for (std::size_t t = 1; t < path_.size(); ++t) {
      std::int32_t needs = -1;
      for (std::size_t u = 0; u < std::min(t, theirs.size()); ++u)
        if (theirs[u] == path_[t]) needs = static_cast<std::int32_t>(u) + 1;
      if (needs >= 0) before_[t].push_back(Dependency{member, needs});
    }
  }
}

bool PlanProgress::heard(std::int32_t agent, std::int32_t reached) {
  const auto it = std::find(others_.begin(), others_.end(), agent);
  if (it == others_.end()) return false;
  std::int32_t& r = othersReached_[static_cast<std::size_t>(it - others_.begin())];
  if (reached <= r) return false;
  r = reached;
  return true;
}

bool PlanProgress::mayEnter(std::size_t index) const {
  if (index >= path_.size()) return false;
  for (const Dependency& d : before_[index])
    if (othersReached_[d.member] < d.needs) return false;
  return true;
}

}  // namespace corca
