// corca's .scenario (Protobuf text) reader, through the file it reads.
#include <cstdint>

#include "common/map/input_error.h"
#include "io/map_files.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    corca::io::loadScenarioFile(corca::fuzz::asFile(data, size, "fuzz.scenario"), 1.0);
  } catch (const corca::InputError&) {
  }
  return 0;
}
