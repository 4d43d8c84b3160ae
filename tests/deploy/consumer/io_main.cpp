// Loads the map file named on the command line with the installed corca::io and prints its size
// and free cells; the DDS adapter's headers and library come from corca::dds.
#include <iostream>

#include "dds/process_main.h"
#include "io/map_files.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto grid = corca::io::loadMapFile(argv[1], 1.0);
  int free = 0;
  for (int i = 0; i < grid.cellCount(); ++i) free += grid.free(grid.cellOf(i)) ? 1 : 0;
  std::cout << grid.width() << " " << grid.height() << " " << free << " "
            << (corca::dds::canLeaveNow("udp") ? "udp" : "-") << "\n";
  return 0;
}
