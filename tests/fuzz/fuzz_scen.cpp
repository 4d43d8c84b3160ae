// MovingAI .scen parser and the instance validation behind it, on a fixed 6x5 map (tiny.map).
#include <cstdint>
#include <string_view>

#include "common/map/input_error.h"
#include "common/map/movingai.h"
#include "common/map/validate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const corca::Grid grid = corca::parseMovingAiMap(
      "type octile\nheight 5\nwidth 6\nmap\n......\n.@....\n......\n...@..\n......\n", "tiny.map");
  try {
    const corca::Scenario s = corca::parseMovingAiScen(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.scen", 1.0);
    corca::validateInstance(grid, corca::takeFirstAgents(s, static_cast<int>(s.agents.size())),
                            0.3, "tiny.map");
  } catch (const corca::InputError&) {
  }
  return 0;
}
