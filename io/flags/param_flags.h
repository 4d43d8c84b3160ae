// A flag for every run parameter, made from the parameter table (common/config/param_table.h).
// Precedence: defaults, then the --config file, then flags given on the command line.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/config/params.h"

namespace corca::flags {

class ParamFlags {
 public:
  ParamFlags();
  void addTo(CLI::App& app);
  // Throws InputError on a bad config file, UsageError on a bad flag value (named by its flag).
  Params resolve() const;
  bool algorithmGiven() const;
  // The --config file, empty when none: an input that no output may replace.
  const std::string& configPath() const { return configPath_; }

 private:
  // A flag's value as given, typed like its Params member (an algorithm as its name).
  using Value = std::variant<std::optional<std::string>, std::optional<double>, std::optional<int>,
                             std::optional<std::int64_t>, std::optional<std::uint32_t>>;
  std::string configPath_;
  std::vector<Value> values_;  // one per table row; sized once, so the flags' bindings hold
};

}  // namespace corca::flags
