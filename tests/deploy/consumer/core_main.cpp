// Parses a MovingAI map given as text with the installed corca::map and prints its size and
// free cells, so that the test compares the numbers.
#include <iostream>

#include "common/map/movingai.h"

int main() {
  const auto grid =
      corca::parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n..@\n...\n", "inline.map");
  int free = 0;
  for (int i = 0; i < grid.cellCount(); ++i) free += grid.free(grid.cellOf(i)) ? 1 : 0;
  std::cout << grid.width() << " " << grid.height() << " " << free << "\n";
  return 0;
}
