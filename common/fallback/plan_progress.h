// Executing a fallback plan without lock-step (docs/fallback-protocol.md, "Execution"): a member
// moves on to its next plan cell as soon as every member that the plan has in that cell before
// it has moved on, as in an action dependency graph (Hoenig et al. 2019). Members learn each
// other's progress from FallbackProgress messages only. The public ORCA*-MAPF instead waits
// until the whole group reached its current cells, so one stuck member freezes everyone.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/protocol/fallback_messages.h"

namespace corca {

class PlanProgress {
 public:
  PlanProgress() = default;
  // `self` is the index of this member's path in `plan.paths`.
  PlanProgress(const FallbackPlan& plan, std::size_t self);

  const std::vector<std::int32_t>& path() const { return path_; }
  std::int32_t reached() const { return reached_; }
  bool done() const { return reached_ + 1 == static_cast<std::int32_t>(path_.size()); }
  // What another member reports having reached; true when that is further than known before.
  bool heard(std::int32_t agent, std::int32_t reached);
  void reach(std::int32_t index) { reached_ = index; }
  // May this member enter path()[index] (index = reached() + 1) now?
  bool mayEnter(std::size_t index) const;

 private:
  struct Dependency {
    std::size_t member;      // index into others_
    std::int32_t needs = 0;  // that member must have reached at least this index
  };
  std::vector<std::int32_t> path_;
  std::int32_t reached_ = -1;
  std::vector<std::int32_t> others_;             // agent ids of the other members
  std::vector<std::int32_t> othersReached_;      // last reported, -1 before any report
  std::vector<std::vector<Dependency>> before_;  // per own path index
};

}  // namespace corca
