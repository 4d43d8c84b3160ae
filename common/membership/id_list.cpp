#include "common/membership/id_list.h"

namespace corca::membership {

std::string idList(const std::vector<std::int32_t>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(ids[i]);
    if (j > i) {
      out += '-';
      out += std::to_string(ids[j]);
    }
    i = j + 1;
  }
  return (ids.size() == 1 ? "agent " : "agents ") + out;
}

std::string blockName(std::int32_t first, std::int32_t count) {
  return count == 1 ? "agent " + std::to_string(first)
                    : "agents " + std::to_string(first) + "-" + std::to_string(first + count - 1);
}

std::vector<std::int32_t> blockIds(std::int32_t first, std::int32_t count) {
  std::vector<std::int32_t> ids;
  for (std::int32_t id = first; id < first + count; ++id) ids.push_back(id);
  return ids;
}

}  // namespace corca::membership
