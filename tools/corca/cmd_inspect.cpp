// `corca inspect`: one recorded frame as a table (position, mode, waypoint, corridor token per
// agent), for debugging a run without a picture.
#include <algorithm>
#include <cstdio>

#include "common/map/input_error.h"
#include "io/record_io.h"
#include "tools/corca/command.h"

namespace corca::cli {
namespace {

const char* modeName(int mode) {
  static const char* const kNames[] = {"orca", "drift", "mapf", "parked"};
  return mode >= 0 && mode < 4 ? kNames[mode] : "?";
}

}  // namespace

Command addInspectCommand(CLI::App& parent) {
  auto record = std::make_shared<std::string>();
  auto frame = std::make_shared<std::int64_t>(-1);
  Command c;
  c.app = parent.add_subcommand("inspect", "Print one frame of a run record as a table");
  c.app->add_option("record", *record, "Run record")->required()->check(CLI::ExistingFile);
  c.app->add_option("--frame", *frame, "Step to print (default: the last)")
      ->check(CLI::NonNegativeNumber);
  c.run = [record, frame] {
    proto::RecordFrame shown;
    io::RecordState state;
    bool found = false;
    std::int64_t lastStep = -1;
    const proto::RecordHeader header = io::readRecord(*record, [&](const proto::RecordFrame& f) {
      lastStep = f.step();
      if (*frame >= 0 && f.step() > *frame) return;
      state.apply(f);
      shown = f;
      found = true;
    });
    if (!found)
      throw InputError(*record, 0, "no frame at or before step " + std::to_string(*frame));
    if (*frame > lastStep)
      throw InputError(*record, 0,
                       "step " + std::to_string(*frame) + " is past the record's last step " +
                           std::to_string(lastStep));
    std::printf("%s %s step %lld\n", header.map().c_str(), header.algo().c_str(),
                static_cast<long long>(shown.step()));
    // -MAPF records also carry each agent's fallback phase and group (docs/fallback-protocol.md).
    const bool fallback = header.agents() > 0 && shown.fallback_group_size() == header.agents() &&
                          static_cast<int>(shown.fallback_phase().size()) == header.agents();
    std::printf("%5s %9s %9s %7s %9s %9s %8s %7s %4s %10s", "agent", "x", "y", "mode", "wp_x",
                "wp_y", "corridor", "token", "dir", "claim_step");
    std::printf(fallback ? " %8s %8s\n" : "\n", "fb_phase", "fb_group");
    for (int i = 0; i < header.agents(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      const bool hasToken = state.tokenCorridor[k] >= 0;
      static const char* const kStatus[] = {"-", "claim", "inside", "granted", "parked"};
      const int status = hasToken ? std::clamp(state.tokenStatus[k], 0, 4) : 0;
      std::printf("%5d %9.3f %9.3f %7s %9.3f %9.3f %8d %7s %4d %10lld", i, shown.positions(2 * i),
                  shown.positions(2 * i + 1), modeName(shown.modes()[k]), state.waypoints[2 * k],
                  state.waypoints[2 * k + 1], state.tokenCorridor[k], kStatus[status],
                  hasToken ? state.tokenDirection[k] : 0, hasToken ? state.tokenClaimStep[k] : 0LL);
      static const char* const kPhase[] = {"none", "collect", "joined", "execute"};
      if (fallback) {
        const int phase = static_cast<unsigned char>(shown.fallback_phase()[k]);
        std::printf(" %8s %8d", kPhase[std::clamp(phase, 0, 3)], shown.fallback_group(i));
      }
      std::printf("\n");
    }
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli
