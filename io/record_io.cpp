#include "io/record_io.h"

#include <google/protobuf/io/zero_copy_stream_impl.h>
#include <google/protobuf/stubs/logging.h>
#include <google/protobuf/util/delimited_message_util.h>

#include <cmath>
#include <stdexcept>

#include "common/map/input_error.h"
#include "io/input_file.h"

namespace corca::io {

RecordWriter::RecordWriter(const std::string& path, const proto::RecordHeader& header,
                           const std::string& shownAs)
    : path_(shownAs.empty() ? path : shownAs), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write record file " + path_);
  put(header);
}

RecordWriter::~RecordWriter() = default;

// Each message reaches the file whole before the next step (encoded first, then one write):
// a process killed at any moment leaves a record that reads up to its last frame (issue 24,
// item 4), and a full disk shows at the frame it hit.
void RecordWriter::put(const google::protobuf::MessageLite& message) {
  std::string bytes;
  bool encoded = false;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    encoded = google::protobuf::util::SerializeDelimitedToZeroCopyStream(message, &stream);
  }
  if (!encoded || !out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) ||
      !out_.flush()) {
    throw std::runtime_error("cannot write record file " + path_);
  }
}

namespace {

// A record is a file corca wrote, but it may have been edited or cut: every size and number the
// readers index or draw with is checked here, once, for every reader (render, inspect, replay).
void checkHeader(const proto::RecordHeader& h, const std::string& path) {
  const auto bad = [&](const std::string& what) {
    return InputError(path, 0, "record header: " + what);
  };
  // 1e6 agents and 1e8 cells are far beyond any run corca can step, and keep every product of
  // them inside 64 bits and every allocation inside what the file could hold.
  constexpr int kMaxAgents = 1000000;
  constexpr long long kMaxCells = 100000000;
  if (h.agents() <= 0 || h.agents() > kMaxAgents)
    throw bad("agent count " + std::to_string(h.agents()) + " is not in 1.." +
              std::to_string(kMaxAgents));
  const long long cells = static_cast<long long>(h.map_width()) * h.map_height();
  if (h.map_width() <= 0 || h.map_height() <= 0 || cells > kMaxCells)
    throw bad("map size " + std::to_string(h.map_width()) + "x" + std::to_string(h.map_height()) +
              " is not usable");
  if (static_cast<long long>(h.blocked().size()) != cells)
    throw bad(std::to_string(h.blocked().size()) + " blocked-cell bytes for a " +
              std::to_string(h.map_width()) + "x" + std::to_string(h.map_height()) + " map");
  if (!std::isfinite(h.cell_size()) || h.cell_size() <= 0.0)
    throw bad("cell size must be a positive number");
  if (!std::isfinite(h.config().radius()) || h.config().radius() < 0.0)
    throw bad("radius must be a number, zero or positive");
  if (h.goals_size() != 2 * h.agents() ||
      (h.starts_size() != 0 && h.starts_size() != 2 * h.agents()))
    throw bad(std::to_string(h.goals_size() / 2) + " goals and " +
              std::to_string(h.starts_size() / 2) + " starts for " + std::to_string(h.agents()) +
              " agents");
  for (const float v : h.goals())
    if (!std::isfinite(v)) throw bad("a goal is not a finite number");
  for (const float v : h.starts())
    if (!std::isfinite(v)) throw bad("a start is not a finite number");
  if (h.routes_size() != 0 && h.routes_size() != h.agents())
    throw bad(std::to_string(h.routes_size()) + " routes for " + std::to_string(h.agents()) +
              " agents");
  for (const proto::AgentRoute& route : h.routes()) {
    for (const int c : route.guidance())
      if (c < 0 || c >= cells) throw bad("a route's cell is off the map");
    if (route.waypoints_size() % 2 != 0) throw bad("a route has an odd number of coordinates");
    for (const float v : route.waypoints())
      if (!std::isfinite(v)) throw bad("a route's waypoint is not a finite number");
  }
  for (const proto::CellList& corridor : h.corridors())
    for (const int c : corridor.cells())
      if (c < 0 || c >= cells) throw bad("a corridor's cell is off the map");
}

void checkFrame(const proto::RecordFrame& f, const proto::RecordHeader& h, std::int64_t index,
                std::int64_t previousStep, const std::string& path) {
  const auto bad = [&](const std::string& what) {
    return InputError(
        path, 0,
        "frame " + std::to_string(index) + " (step " + std::to_string(f.step()) + "): " + what);
  };
  const int agents = h.agents();
  if (f.step() < 0 || f.step() < previousStep) throw bad("steps must not go back");
  if (f.positions_size() != 2 * agents || static_cast<int>(f.modes().size()) != agents)
    throw bad(std::to_string(f.positions_size() / 2) + " positions and " +
              std::to_string(f.modes().size()) + " modes for " + std::to_string(agents) +
              " agents");
  for (const float v : f.positions())
    if (!std::isfinite(v)) throw bad("a position is not a finite number");
  for (const float v : f.waypoints())
    if (!std::isfinite(v)) throw bad("a waypoint is not a finite number");
  for (const int a : f.changed())
    if (a < 0 || a >= agents) throw bad("changed agent " + std::to_string(a) + " does not exist");
  for (const int a : f.contacts())
    if (a < 0 || a >= agents) throw bad("contact agent " + std::to_string(a) + " does not exist");
  if (!f.fallback_phase().empty() && static_cast<int>(f.fallback_phase().size()) != agents)
    throw bad("fallback phases for another agent count");
  if (f.fallback_group_size() != 0 && f.fallback_group_size() != agents)
    throw bad("fallback groups for another agent count");
}

}  // namespace

void RecordWriter::finish() {
  // Every frame was flushed as it came; a failure may still show at close.
  out_.flush();
  const bool flushed = static_cast<bool>(out_);
  out_.close();
  if (!flushed || !out_) throw std::runtime_error("cannot write record file " + path_);
}

void RecordWriter::write(const proto::RecordFrame& frame) {
  put(frame);
}

void RecordState::apply(const proto::RecordFrame& frame) {
  const std::size_t agents = static_cast<std::size_t>(frame.positions_size() / 2);
  waypoints.resize(2 * agents, 0.0f);
  tokenCorridor.resize(agents, -1);
  tokenClaimStep.resize(agents, 0);
  tokenStatus.resize(agents, 0);
  tokenDirection.resize(agents, 0);
  for (int k = 0; k < frame.changed_size(); ++k) {
    const auto i = static_cast<std::size_t>(frame.changed(k));
    if (i >= agents) continue;
    if (2 * k + 1 < frame.waypoints_size()) {
      waypoints[2 * i] = frame.waypoints(2 * k);
      waypoints[2 * i + 1] = frame.waypoints(2 * k + 1);
    }
    if (k < frame.token_corridor_size()) tokenCorridor[i] = frame.token_corridor(k);
    if (k < frame.token_claim_step_size()) tokenClaimStep[i] = frame.token_claim_step(k);
    if (static_cast<std::size_t>(k) < frame.token_status().size())
      tokenStatus[i] = frame.token_status()[static_cast<std::size_t>(k)];
    if (static_cast<std::size_t>(k) < frame.token_direction().size()) {
      tokenDirection[i] = frame.token_direction()[static_cast<std::size_t>(k)];
    }
  }
}

proto::RecordHeader readRecord(const std::string& path,
                               const std::function<void(const proto::RecordFrame&)>& onFrame) {
  checkInputFile(path);
  // A string field that is not UTF-8 fails the parse, which is our one error line; protobuf would
  // log a line of its own about it first.
  const google::protobuf::LogSilencer quiet;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read file");
  google::protobuf::io::IstreamInputStream stream(&in);
  proto::RecordHeader header;
  bool clean = false;
  if (!google::protobuf::util::ParseDelimitedFromZeroCopyStream(&header, &stream, &clean) ||
      header.agents() <= 0) {
    throw InputError(path, 0, "not a corca run record");
  }
  checkHeader(header, path);
  std::int64_t previousStep = 0;
  proto::RecordFrame frame;
  for (std::int64_t index = 0;; ++index) {
    frame.Clear();  // parsing a delimited message merges into what is there
    if (!google::protobuf::util::ParseDelimitedFromZeroCopyStream(&frame, &stream, &clean)) {
      if (clean) break;
      throw InputError(path, 0, "record truncated after frame " + std::to_string(index));
    }
    checkFrame(frame, header, index, previousStep, path);
    previousStep = frame.step();
    onFrame(frame);
  }
  return header;
}

}  // namespace corca::io
