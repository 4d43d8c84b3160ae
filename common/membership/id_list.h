// How the run's messages name agents: "agent 3", "agents 3, 7-9", "agents 2-5".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace corca::membership {

// Sorted ids, runs of consecutive ids joined: "agent 3" or "agents 3, 7-9".
std::string idList(const std::vector<std::int32_t>& ids);
// The block first .. first + count - 1: "agent 3" or "agents 2-5".
std::string blockName(std::int32_t first, std::int32_t count);
// first .. first + count - 1.
std::vector<std::int32_t> blockIds(std::int32_t first, std::int32_t count);

}  // namespace corca::membership
