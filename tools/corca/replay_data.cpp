#include "tools/corca/replay_data.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "common/map/input_error.h"
#include "io/record_io.h"
#include "tools/corca/base64.h"

namespace corca::cli {
namespace {

// Typed arrays in the page read the bytes in the machine's order, which is little-endian on
// every browser platform; so must the writer's be.
static_assert(std::endian::native == std::endian::little);

// Positions and modes of one frame take about 5 bytes per agent, 6.7 once in base64.
constexpr double kFrameBytesBudget = 15e6;
constexpr double kBytesPerAgentFrame = 5.0 * 4.0 / 3.0;

template <typename T>
std::string b64(const std::vector<T>& values) {
  return base64Encode(
      std::string_view(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
}

// Map names come from files; JSON strings must escape them, and "</" must not end the script.
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == '<' || c == '>') {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Events (waypoint, token, contact) keyed by the kept frame they show from.
struct Events {
  std::vector<std::int32_t> frame, agent;
  void add(std::int32_t f, std::int32_t a) {
    frame.push_back(f);
    agent.push_back(a);
  }
};

}  // namespace

std::string replayJson(const std::string& recordPath, const ReplayBudget& budget) {
  // The first pass counts frames (and yields the header), so the stride is known before
  // anything is kept; reading twice is cheaper than holding every float frame.
  long long recorded = 0;
  const proto::RecordHeader header =
      io::readRecord(recordPath, [&](const proto::RecordFrame&) { ++recorded; });
  if (recorded == 0) throw InputError(recordPath, 0, "record has no frames");
  const int agents = header.agents();
  const int width = header.map_width();
  const int height = header.map_height();
  if (agents <= 0 || width <= 0 || height <= 0 ||
      header.blocked().size() != static_cast<std::size_t>(width) * height ||
      header.goals_size() != 2 * agents)
    throw InputError(recordPath, 0, "record header is inconsistent (agents, map size, goals)");
  const double extentX = width * header.cell_size();
  const double extentY = height * header.cell_size();

  long long maxFrames = budget.maxFrames;
  if (maxFrames <= 0)
    maxFrames = std::max<long long>(
        1000, static_cast<long long>(kFrameBytesBudget / (agents * kBytesPerAgentFrame)));
  const long long stride = std::max<long long>(1, (recorded + maxFrames - 1) / maxFrames);

  std::vector<std::int32_t> steps;
  std::vector<std::uint16_t> positions;
  std::vector<std::uint8_t> modes;
  Events waypoints, tokens;
  std::vector<float> waypointXY;
  std::vector<std::int32_t> tokenCorridor;
  std::vector<std::uint8_t> tokenStatus, tokenDirection;
  std::set<std::pair<std::int32_t, std::int32_t>> contacts;  // (kept frame, agent)
  long long index = 0;
  io::readRecord(recordPath, [&](const proto::RecordFrame& f) {
    if (f.positions_size() != 2 * agents || static_cast<int>(f.modes().size()) != agents)
      throw InputError(recordPath, 0,
                       "frame at step " + std::to_string(f.step()) + " has the wrong agent count");
    const long long r = index++;
    // An event between kept frames shows from the next kept one: nothing is lost, only delayed.
    const auto kept = static_cast<std::int32_t>((r + stride - 1) / stride);
    if (r % stride == 0 || r == recorded - 1) {
      steps.push_back(static_cast<std::int32_t>(f.step()));
      // 16 bits over the map's extent: 1 mm on a 64 m map, 5 mm on warehouse's 321 m.
      for (int k = 0; k < 2 * agents; ++k) {
        const double q = std::round(f.positions(k) / (k % 2 == 0 ? extentX : extentY) * 65535.0);
        positions.push_back(static_cast<std::uint16_t>(std::clamp(q, 0.0, 65535.0)));
      }
      modes.insert(modes.end(), f.modes().begin(), f.modes().end());
    }
    for (int k = 0; k < f.changed_size(); ++k) {
      const std::int32_t a = f.changed(k);
      if (a < 0 || a >= agents) continue;
      const auto at = static_cast<std::size_t>(k);
      waypoints.add(kept, a);
      waypointXY.push_back(2 * k + 1 < f.waypoints_size() ? f.waypoints(2 * k) : 0.0f);
      waypointXY.push_back(2 * k + 1 < f.waypoints_size() ? f.waypoints(2 * k + 1) : 0.0f);
      tokens.add(kept, a);
      tokenCorridor.push_back(k < f.token_corridor_size() ? f.token_corridor(k) : -1);
      tokenStatus.push_back(
          at < f.token_status().size() ? static_cast<std::uint8_t>(f.token_status()[at]) : 0);
      tokenDirection.push_back(
          at < f.token_direction().size() ? static_cast<std::uint8_t>(f.token_direction()[at]) : 0);
    }
    for (const std::int32_t a : f.contacts())
      if (a >= 0 && a < agents) contacts.emplace(kept, a);
  });
  Events contactEvents;
  for (const auto& [frame, agent] : contacts) contactEvents.add(frame, agent);

  // Routes and corridors as flat lists with offsets: one typed array each instead of thousands.
  std::vector<std::int32_t> routeOffsets{0}, routeCells, planOffsets{0}, corridorOffsets{0},
      corridorCells;
  std::vector<float> planXY;
  for (const proto::AgentRoute& route : header.routes()) {
    routeCells.insert(routeCells.end(), route.guidance().begin(), route.guidance().end());
    routeOffsets.push_back(static_cast<std::int32_t>(routeCells.size()));
    planXY.insert(planXY.end(), route.waypoints().begin(), route.waypoints().end());
    planOffsets.push_back(static_cast<std::int32_t>(planXY.size() / 2));
  }
  for (const proto::CellList& corridor : header.corridors()) {
    corridorCells.insert(corridorCells.end(), corridor.cells().begin(), corridor.cells().end());
    corridorOffsets.push_back(static_cast<std::int32_t>(corridorCells.size()));
  }
  const std::vector<std::uint8_t> blocked(header.blocked().begin(), header.blocked().end());
  const std::vector<float> goals(header.goals().begin(), header.goals().end());

  std::string json = "{";
  // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on "\"" + std::string(key).
  const auto field = [&json](const char* key, const std::string& value) {
    if (json.size() > 1) json += ',';
    json += '"';
    json += key;
    json += "\":";
    json += value;
  };
  const auto number = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", v);
    return std::string(buffer);
  };
  field("version", jsonString(header.version()));
  field("map", jsonString(header.map()));
  field("scen", jsonString(header.scen()));
  field("algo", jsonString(header.algo()));
  field("agents", number(agents));
  field("width", number(width));
  field("height", number(height));
  field("cell", number(header.cell_size()));
  field("dt", number(header.config().dt()));
  field("radius", number(header.config().radius()));
  field("every", number(std::max(1, header.every())));
  field("stride", number(static_cast<double>(stride)));
  field("recordedFrames", number(static_cast<double>(recorded)));
  field("hasRoutes", header.routes_size() == agents ? "true" : "false");
  field("blocked", jsonString(b64(blocked)));
  field("steps", jsonString(b64(steps)));
  field("positions", jsonString(b64(positions)));
  field("modes", jsonString(b64(modes)));
  field("goals", jsonString(b64(goals)));
  field("wpFrame", jsonString(b64(waypoints.frame)));
  field("wpAgent", jsonString(b64(waypoints.agent)));
  field("wpXY", jsonString(b64(waypointXY)));
  field("tokFrame", jsonString(b64(tokens.frame)));
  field("tokAgent", jsonString(b64(tokens.agent)));
  field("tokCorridor", jsonString(b64(tokenCorridor)));
  field("tokStatus", jsonString(b64(tokenStatus)));
  field("tokDirection", jsonString(b64(tokenDirection)));
  field("contactFrame", jsonString(b64(contactEvents.frame)));
  field("contactAgent", jsonString(b64(contactEvents.agent)));
  field("routeOffsets", jsonString(b64(routeOffsets)));
  field("routeCells", jsonString(b64(routeCells)));
  field("planOffsets", jsonString(b64(planOffsets)));
  field("planXY", jsonString(b64(planXY)));
  field("corridorOffsets", jsonString(b64(corridorOffsets)));
  field("corridorCells", jsonString(b64(corridorCells)));
  return json + "}";
}

}  // namespace corca::cli
