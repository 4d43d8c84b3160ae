// Config files (Protobuf text over the defaults, ranges checked), through the file they are.
#include <cstdint>

#include "common/map/input_error.h"
#include "io/config_io.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    corca::io::loadConfigFile(corca::fuzz::asFile(data, size, "fuzz.txtpb"), corca::Params{});
  } catch (const corca::InputError&) {
  }
  return 0;
}
