// MovingAI .map parser: any text ends in a Grid or one InputError.
#include <cstdint>
#include <string_view>

#include "common/map/input_error.h"
#include "common/map/movingai.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const corca::Grid grid = corca::parseMovingAiMap(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.map", 1.0);
    (void)grid.blocked(corca::Cell{grid.width() - 1, grid.height() - 1});
  } catch (const corca::InputError&) {
  }
  return 0;
}
