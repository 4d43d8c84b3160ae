// The --map, --scen and --agents flags of every program that works on one instance.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "io/instance.h"

namespace corca::flags {

struct InstanceFlags {
  std::string map;
  std::string scen;
  int agents = 0;
  void addTo(CLI::App& app);
  io::Instance load(const Params& params) const {
    return io::loadInstance(map, scen, agents, params);
  }
};

}  // namespace corca::flags
