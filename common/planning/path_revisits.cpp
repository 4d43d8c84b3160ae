#include "common/planning/path_revisits.h"

#include <map>

namespace corca {

std::vector<Cell> withoutRevisits(const std::vector<Cell>& path) {
  std::map<Cell, std::size_t> lastVisit;
  for (std::size_t i = 0; i < path.size(); ++i) lastVisit[path[i]] = i;
  std::vector<Cell> out;
  out.reserve(lastVisit.size());
  for (std::size_t i = 0; i < path.size(); i = lastVisit[path[i]] + 1) out.push_back(path[i]);
  return out;
}

}  // namespace corca
