// The one definition of each run parameter besides its member and default in Params: its config
// field (and so its flag), the range checkParams enforces, its unit and a one-line meaning. The
// flags (io/flags/param_flags.h), the config file and result I/O (io/config_io.h) and the
// `--help` texts are made from this table; docs/cli.md's table is checked against it by a test,
// and so are config.proto's fields.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <variant>

#include "common/config/params.h"

namespace corca {

// What checkParams accepts for a value.
enum class ParamRange {
  kAny,          // every value of the type
  kPositive,     // finite and above zero
  kNonNegative,  // finite and zero or above
  kOpenUnit,     // finite and strictly between 0 and 1
  kAlgorithm,    // one of algorithmNames()
  // one of tokenProtocolNames(), or unset
  kTokenProtocol,
};

using ParamMember =
    std::variant<Algorithm Params::*, double Params::*, std::optional<double> Params::*,
                 int Params::*, std::int64_t Params::*, std::uint32_t Params::*,
                 std::optional<TokenProtocol> Params::*>;

struct ParamInfo {
  const char* name;  // the config field, snake_case; the flag is --name with '-' for '_'
  ParamMember member;
  ParamRange range;
  const char* unit;     // "" for plain numbers and names
  const char* meaning;  // one line, for --help and docs/cli.md
  // For an optional member: the value it takes while unset.
  double (*unset)(const Params&) = nullptr;
  // The largest value accepted (inclusive); infinity for none beyond the range's.
  double max = std::numeric_limits<double>::infinity();
  // The smallest value accepted (inclusive) where the range's own bound is not enough.
  double min = -std::numeric_limits<double>::infinity();
};

// Every field of Params, in the order checkParams judges them.
std::span<const ParamInfo> paramTable();

// "--max-speed" for max_speed.
std::string flagName(const ParamInfo& info);
// "positive", "zero or positive", ...: how docs/cli.md states the range.
std::string rangeText(const ParamInfo& info);
// The value in `p` as a config file would write it ("0.3", "30000", "orca"); "unset" for an
// optional member without a value.
std::string valueText(const Params& p, const ParamInfo& info);
// "field: reason" when the value in `p` is out of its range.
std::optional<std::string> checkParam(const Params& p, const ParamInfo& info);

}  // namespace corca
