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
#include "common/faults/fault_spec.h"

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
  // --fault, for the commands that run agents in steps (run, sweep, launch).
  void addFaultTo(CLI::App& app);
  // The --fault spec (docs/resilience.md); no faults when not given. Throws UsageError naming
  // the token that does not parse.
  faults::FaultSpec faultSpec() const;
  const std::optional<std::string>& faultText() const { return fault_; }

 private:
  // A flag's value as given, typed like its Params member (an algorithm as its name).
  using Value = std::variant<std::optional<std::string>, std::optional<double>, std::optional<int>,
                             std::optional<std::int64_t>, std::optional<std::uint32_t>>;
  std::string configPath_;
  std::vector<Value> values_;  // one per table row; sized once, so the flags' bindings hold
  std::optional<std::string> fault_;
};

// --fault SPEC on `app`, for programs that take it without the run parameters (the DDS
// processes); parseFaultFlag reads it as ParamFlags::faultSpec does.
void addFaultFlag(CLI::App& app, std::optional<std::string>& spec);
faults::FaultSpec parseFaultFlag(const std::optional<std::string>& spec);

}  // namespace corca::flags
