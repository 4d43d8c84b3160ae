// The delay-proof corridor handshake (issue 21 item 1, "Corridor tokens"; issue 22 item 3,
// "Safety under delay"; docs/corridor-tokens.md, "Under delay: the handshake"). It keeps the
// guarantee of the corridor tokens, never two agents moving opposite ways inside one corridor,
// for any delay, loss, duplication and reordering of messages, where the step rule
// (corridor_token.h) needs every token of step k seen at step k+1 and takes silence for release.
//
// The group of a corridor (every agent whose plan uses it, both directions) is known from the plan
// before anyone moves. Each member publishes every cycle a state token: its claim (a sequence
// number new for every claim, a direction, a date) and the claims of others it acknowledges. An
// acknowledgement of (X, s) is a promise: "I am not granted or inside in the direction opposite
// to yours, and I will not enter in that direction until I see your claim s released". A member
// enters for its claim s only holding, from every other live member, a token that acknowledges
// (itself, s), and bound by no promise to an opposite claim; of two opposite claimants bound to
// each other, the one whose claim precedes in (date, agent) may pass over its promise, the other
// stays bound. Tokens are versioned per sender: the newest wins, so duplicates and reordering
// are harmless, and loss only delays. Release is explicit (a newer token, idle or with another
// claim); a lost member's claims and promises are dropped by the run's loss verdict alone.
//
// Pure: fed with values, time is a number chosen by the caller (a step or seconds), no clocks.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace corca {

enum class HandshakeStatus : std::uint8_t {
  kIdle = 0,     // no claim: outside, or left (the release of its last claim)
  kClaim = 1,    // wants to enter in `direction`, not granted yet
  kGranted = 2,  // may enter, and is on its way in
  kInside = 3,   // inside the corridor
  // Left the group: will never enter this corridor again (every traversal of its plan through it
  // is behind it), so it acknowledges nothing and nobody waits for its acknowledgement. Final.
  kDone = 4,
};

struct HandshakeAck {
  std::int32_t agent = 0;
  std::int64_t seq = 0;  // the claim of `agent` acknowledged
  bool operator==(const HandshakeAck&) const = default;
};

struct HandshakeToken {
  std::int32_t agent = 0;
  std::int32_t corridor = -1;
  std::uint64_t version = 0;  // grows with every token the sender publishes; 0: none yet
  std::int64_t seq = 0;       // the sender's current (or, idle, last) claim; 0: none yet
  HandshakeStatus status = HandshakeStatus::kIdle;
  std::int8_t direction = 0;  // 0: from end 0 towards end 1, 1: the opposite
  std::int64_t date = 0;      // when the claim was made (arrival at the corridor); fixed per seq
  std::vector<HandshakeAck> acks;  // ascending by agent, at most one per agent
  // Carried for the rules layered on top (the same-direction order and parked agents of
  // corridor_token.h: handshake_layer.h); the handshake itself never reads them. How deep the
  // claim's traversal goes (CorridorToken::reach), whether it ends inside there, and, idle,
  // whether the sender is parked inside the corridor at cell `reach`.
  std::int32_t reach = -1;
  bool stops = false;
  bool parked = false;
  bool operator==(const HandshakeToken&) const = default;
};

// Whether claim (dateA, agentA) precedes claim (dateB, agentB): the total order of claims.
inline bool claimPrecedes(std::int64_t dateA, std::int32_t agentA, std::int64_t dateB,
                          std::int32_t agentB) {
  return dateA != dateB ? dateA < dateB : agentA < agentB;
}

// One member's side of the handshake for one corridor.
//
// A cycle: receive() whatever tokens arrived (any number, any order), memberLost() for every loss
// verdict, then the intent (claim(), tryEnter(), entered(), release()), then publish(), whose
// token goes to every other member of the group.
class CorridorHandshake {
 public:
  // `group`: every agent whose plan uses `corridor`, `self` among them or not; duplicates are
  // ignored. Throws std::invalid_argument when `self` is negative.
  CorridorHandshake(std::int32_t self, std::int32_t corridor, std::vector<std::int32_t> group);

  // An agent whose plan starts inside the corridor, moving in `direction`, when the plan makes it
  // the holder there (no agent of the other direction starts inside: fleet_plan.h). Inside from
  // the start, with claim 1 dated -1, ahead of every claim from outside. Only before anything else.
  void startInside(std::int8_t direction);

  // A restarted member (docs/corridor-tokens.md, "What a lost member costs"): its versions and
  // seqs start above every one an earlier incarnation can have used, `incarnation` in their high
  // 32 bits, so that its tokens are not taken for stale copies. Only before anything else.
  void startIncarnation(std::uint32_t incarnation);

  // Wants to enter in `direction`: a new claim dated `date` (its arrival at the corridor). Calling
  // it again re-dates (or turns) the claim: that is a release and a new claim, with a new seq, so
  // every member's acknowledgement is asked afresh. Throws std::logic_error while granted or
  // inside (a grant is given up by release() first).
  void claim(std::int8_t direction, std::int64_t date);
  // Whether the current claim may enter now (see the class comment); when it may, the grant is
  // taken: the status becomes kGranted and stays until release(). False without a claim.
  bool tryEnter();
  // Granted, now inside. Throws std::logic_error when not granted.
  void entered();
  // Left the corridor, gave up a grant before entering, or drops a claim; also parked inside at
  // its goal (a parked agent moves in no direction). Releases the current claim.
  void release();
  // Done with the corridor for good (kDone): releases, and goes on publishing only that, so that
  // every member learns it, however many tokens are lost. Only when the agent will never enter
  // it again: a member that leaves the group and enters anyway breaks the guarantee. Throws
  // std::logic_error while granted or inside.
  void leave();

  // A token from another member: kept when newer than what is known of its sender. Tokens of
  // other corridors, of agents outside the group, of lost members and the member's own are
  // ignored. A kDone token takes its sender out of the group, like a loss verdict.
  void receive(const HandshakeToken& token);
  // The run's loss verdict on `agent` (its lease ran out: the process is gone and its robot
  // stopped): its acknowledgement is no longer needed, its claim no longer holds anyone back.
  // Final: its tokens are ignored from then on.
  void memberLost(std::int32_t agent);

  // What the layer above publishes with every token from now on (HandshakeToken::reach, stops,
  // parked); nothing of the handshake depends on it.
  void describe(std::int32_t reach, bool stops, bool parked) {
    reach_ = reach;
    stops_ = stops;
    parked_ = parked;
  }

  // The token to publish now (new acknowledgements are decided here); every call is a new version.
  HandshakeToken publish();

  HandshakeStatus status() const { return status_; }
  std::int64_t seq() const { return seq_; }
  std::int8_t direction() const { return direction_; }
  std::int64_t date() const { return date_; }
  std::int32_t self() const { return self_; }
  std::int32_t corridor() const { return corridor_; }
  // The newest token received from `agent` (nullptr: none, a lost member, or not in the group),
  // for rules layered on top (same-direction order, parked agents: corridor_token.h). Its acks
  // are only the one of this member's claims, if any: nothing else reads the others.
  const HandshakeToken* newestOf(std::int32_t agent) const;
  // Why the current claim may not enter yet (for logs and tests): the first member whose
  // acknowledgement is missing, or the first member whose opposite claim this one is bound to.
  struct Blocker {
    std::int32_t agent = -1;
    bool bound = false;  // false: no acknowledgement from it; true: bound by a promise to it
  };
  std::optional<Blocker> blocker() const;
  // Calls f(token) for the newest token of every live member that has sent one, ascending by agent.
  template <class F>
  void forEachNewest(F&& f) const {
    for (const Member& m : members_)
      if (!m.lost && m.newest) f(*m.newest);
  }

 private:
  struct Member {
    std::int32_t agent = 0;
    bool lost = false;  // by the run's verdict, or it left the group (kDone)
    std::optional<HandshakeToken> newest;
    // The promise given to this member's claim (its seq, direction and date); seq 0: none.
    std::int64_t promisedSeq = 0;
    std::int8_t promisedDirection = 0;
    std::int64_t promisedDate = 0;
  };

  Member* find(std::int32_t agent);
  const Member* find(std::int32_t agent) const;
  // Whether `m`'s newest token acknowledges this member's current claim.
  bool acksMine(const Member& m) const;
  // Whether the promise to `m` binds the current claim: an opposite claim, unreleased, and not one
  // this claim may pass over (it holds m's acknowledgement and precedes m's claim).
  bool boundBy(const Member& m) const;
  // The acknowledgement policy for `m`'s newest token (liveness and fairness; safety only needs
  // that no opposite claim is acknowledged while granted or inside).
  bool wouldAck(const Member& m) const;

  std::int32_t self_;
  std::int32_t corridor_;
  std::vector<Member> members_;  // ascending by agent, without self
  std::uint64_t version_ = 0;
  std::int64_t seq_ = 0;
  HandshakeStatus status_ = HandshakeStatus::kIdle;
  std::int8_t direction_ = 0;
  std::int64_t date_ = 0;
  std::int32_t reach_ = -1;
  bool stops_ = false;
  bool parked_ = false;
};

}  // namespace corca
