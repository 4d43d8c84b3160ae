// Messages of the -MAPF fallback (paper, Related Work: ORCA*-MAPF; Experiment: the 250-step
// deadlock threshold). A stalled group agrees on one discrete plan by these messages only; the
// full protocol and each message's delivery rule are in docs/fallback-protocol.md.
//
// Two delivery rules, both implemented by the bus (common/engine/fallback_bus.h):
//  - range-delivered: to every agent within the observation range of the sender's AgentState
//    position published for the same step (the strict-distance test of AgentState delivery);
//  - addressed: to the agent ids listed in `recipients`, at any distance.
// A message sent at step k is delivered at step k+1, ordered by sender id then message order.
// Plain structs of integers and vectors so that they mirror one to one into DDS IDL.
#pragma once

#include <compare>
#include <cstdint>
#include <vector>

#include "common/geometry/vec2.h"

namespace corca {

// Groups are ordered by (requestStep, initiator): earlier requests first, ties by lower id. The
// pair identifies a group for its whole life.
struct FallbackGroupKey {
  std::int32_t initiator = -1;  // also the group's leader: it solves the instance
  std::int64_t requestStep = -1;
  friend bool operator==(const FallbackGroupKey&, const FallbackGroupKey&) = default;
  friend std::strong_ordering operator<=>(const FallbackGroupKey& a, const FallbackGroupKey& b) {
    if (const auto c = a.requestStep <=> b.requestStep; c != 0) return c;
    return a.initiator <=> b.initiator;
  }
};

// Range-delivered. "Join my group": sent by an initiator (hop 0) and relayed once by every agent
// that joined on a hop-0 request (hop 1), so that neighbours of neighbours are reached.
struct FallbackRequest {
  std::int32_t sender = 0;
  FallbackGroupKey group;
  std::int8_t hop = 0;
};

// A neighbour an agent sees, reported so the leader knows the non-members in the window.
struct SeenAgent {
  std::int32_t id = 0;
  std::int32_t cell = 0;  // Grid::index of the cell of its position
};

// Addressed to the group's initiator. The joiner's state and route.
struct FallbackJoin {
  std::int32_t sender = 0;
  FallbackGroupKey group;
  std::vector<std::int32_t> recipients;  // {group.initiator}
  Vec2 position = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  // The rest of the route from `position`: the current waypoint first, the goal last.
  std::vector<Vec2> route;
  std::vector<SeenAgent> seen;  // every agent whose state was delivered to the joiner this step
};

// One member's part of a plan: start cell first, local goal last, one cell per plan step.
struct MemberPath {
  std::int32_t agent = 0;
  std::vector<std::int32_t> cells;  // Grid::index values
};

// Addressed to every agent that joined (members and joiners left out alike). `solved` false or
// no entry for a recipient: the recipient is released and returns to its normal mode.
struct FallbackPlan {
  std::int32_t sender = 0;
  FallbackGroupKey group;
  std::vector<std::int32_t> recipients;
  bool solved = false;
  std::int64_t deadline = 0;  // step at which every member gives up and the group dissolves
  std::vector<MemberPath> paths;
};

// Addressed to the other members of a plan, every step while executing it: how far along its
// path the sender is (the index of the last plan cell it reached, -1 before its start cell).
struct FallbackProgress {
  std::int32_t sender = 0;
  FallbackGroupKey group;
  std::vector<std::int32_t> recipients;
  std::int32_t reached = -1;
};

// What the bus delivers to one agent in one step, in delivery order (sender id, then message
// order).
struct FallbackInbox {
  std::vector<const FallbackRequest*> requests;
  std::vector<const FallbackJoin*> joins;
  std::vector<const FallbackPlan*> plans;
  std::vector<const FallbackProgress*> progress;
  void clear() {
    requests.clear();
    joins.clear();
    plans.clear();
    progress.clear();
  }
};

// What one agent sends in one step: part of its Decision, published after the step.
struct FallbackOutbox {
  std::vector<FallbackRequest> requests;
  std::vector<FallbackJoin> joins;
  std::vector<FallbackPlan> plans;
  std::vector<FallbackProgress> progress;
};

}  // namespace corca
