// Run records: whatever readRecord hands a reader must be what it promises (io/record_io.h), so
// the target indexes every frame as render and inspect do.
#include <cstdint>

#include "common/map/input_error.h"
#include "io/record_io.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    int agents = -1;
    float sum = 0.0f;
    const corca::proto::RecordHeader header = corca::io::readRecord(
        corca::fuzz::asFile(data, size, "fuzz.rec"), [&](const corca::proto::RecordFrame& f) {
          if (agents < 0) agents = f.positions_size() / 2;
          for (int i = 0; i < agents; ++i)
            sum += f.positions(2 * i) + f.positions(2 * i + 1) +
                   static_cast<float>(f.modes()[static_cast<std::size_t>(i)]);
        });
    if (agents >= 0 && agents != header.agents()) __builtin_trap();
    const std::size_t cells = static_cast<std::size_t>(header.map_width()) * header.map_height();
    if (header.blocked().size() != cells) __builtin_trap();
    (void)sum;
  } catch (const corca::InputError&) {
  }
  return 0;
}
