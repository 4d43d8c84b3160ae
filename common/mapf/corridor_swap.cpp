#include "common/mapf/corridor_swap.h"

namespace corca::mapf {

int CorridorSwap::exits(int v, int back, int& exit) const {
  int count = 0;
  for (int u : graph_.neighbours(v)) {
    if (u == back) continue;
    const int there = occupiedNow_[u];
    if (graph_.neighbours(u).size() == 1 && there != -1 && dist_.dist(there, u) == 0) continue;
    ++count;
    exit = u;
  }
  return count;
}

bool CorridorSwap::required(int pusher, int puller, int pusherAt, int pullerAt) const {
  // Walk the pair forward while the pusher keeps gaining; distances strictly fall, so it ends.
  while (dist_.dist(pusher, pullerAt) < dist_.dist(pusher, pusherAt)) {
    int exit = -1;
    const int count = exits(pullerAt, pusherAt, exit);
    if (count >= 2) return false;  // the puller can step aside
    if (count == 0) break;         // dead end: the puller cannot be driven any further
    pusherAt = pullerAt;
    pullerAt = exit;
  }
  const bool pullerWantsBack = dist_.dist(puller, pusherAt) < dist_.dist(puller, pullerAt);
  const bool pusherStillNeedsIt = dist_.dist(pusher, pusherAt) == 0 ||
                                  dist_.dist(pusher, pullerAt) < dist_.dist(pusher, pusherAt);
  return pullerWantsBack && pusherStillNeedsIt;
}

bool CorridorSwap::possible(int towards, int from) const {
  int previous = towards;
  int at = from;
  // A corridor visits each vertex once before closing on itself; the cap only guards that.
  for (int steps = 0; at != towards && steps <= graph_.cellCount(); ++steps) {
    int exit = -1;
    const int count = exits(at, previous, exit);
    if (count >= 2) return true;
    if (count == 0) return false;
    previous = at;
    at = exit;
  }
  return false;
}

}  // namespace corca::mapf
