// The data of a replay page: a run record read back, decimated to a frame budget and quantised,
// as one JSON object whose arrays are base64 typed arrays (see replay_viewer.html for the reader).
#pragma once

#include <string>

namespace corca::cli {

struct ReplayBudget {
  // At most this many frames; 0 picks as many as keep positions and modes near 15 MB, so 200
  // agents over 30000 steps stay well under 25 MB (docs/replay.md).
  long long maxFrames = 0;
};

// Throws InputError on a missing, truncated or foreign record.
std::string replayJson(const std::string& recordPath, const ReplayBudget& budget);

}  // namespace corca::cli
