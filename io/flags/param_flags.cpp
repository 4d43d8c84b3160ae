#include "io/flags/param_flags.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <type_traits>

#include "common/config/param_table.h"
#include "common/faults/fault_parse.h"
#include "common/map/input_error.h"
#include "io/config_io.h"
#include "io/flags/usage.h"

namespace corca::flags {
namespace {

std::string helpText(const ParamInfo& info) {
  std::string text = info.meaning;
  if (info.range == ParamRange::kAlgorithm || info.range == ParamRange::kTokenProtocol)
    text += ": " + rangeText(info);
  // The default, with its unit: "(0.3 m)".
  const std::string value = valueText(Params{}, info);
  const bool unitless = *info.unit == '\0' || value == "unset";
  text += " (" + value + (unitless ? "" : std::string(" ") + info.unit) + ")";
  text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

template <class Member>
struct FlagType;
template <>
struct FlagType<Algorithm Params::*> {
  using type = std::string;
};
template <>
struct FlagType<std::optional<TokenProtocol> Params::*> {
  using type = std::string;
};
template <>
struct FlagType<double Params::*> {
  using type = double;
};
template <>
struct FlagType<std::optional<double> Params::*> {
  using type = double;
};
template <>
struct FlagType<int Params::*> {
  using type = int;
};
template <>
struct FlagType<std::int64_t Params::*> {
  using type = std::int64_t;
};
template <>
struct FlagType<std::uint32_t Params::*> {
  using type = std::uint32_t;
};

}  // namespace

ParamFlags::ParamFlags() {
  for (const ParamInfo& info : paramTable()) {
    std::visit(
        [&](auto member) {
          using T = typename FlagType<decltype(member)>::type;
          values_.emplace_back(std::optional<T>{});
        },
        info.member);
  }
}

void ParamFlags::addTo(CLI::App& app) {
  app.add_option("--config", configPath_,
                 "Config file (corca.proto.Config in Protobuf text format)")
      ->check(CLI::ExistingFile);
  const auto table = paramTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    std::visit([&](auto& value) { app.add_option(flagName(table[i]), value, helpText(table[i])); },
               values_[i]);
  }
}

void ParamFlags::addFaultTo(CLI::App& app) {
  addFaultFlag(app, fault_);
}

void addFaultFlag(CLI::App& app, std::optional<std::string>& spec) {
  app.add_option("--fault", spec,
                 "Network faults on agent-to-agent messages, in steps: e.g. "
                 "latency=100ms,jitter=30ms,loss=5% (docs/resilience.md) (none)")
      ->type_name("SPEC");
}

faults::FaultSpec parseFaultFlag(const std::optional<std::string>& spec) {
  if (!spec) return {};
  try {
    return faults::parseFaultSpec(*spec);
  } catch (const faults::FaultSpecError& e) {
    throw UsageError(std::string("--fault: ") + e.what());
  }
}

faults::FaultSpec ParamFlags::faultSpec() const {
  return parseFaultFlag(fault_);
}

bool ParamFlags::algorithmGiven() const {
  const auto table = paramTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].range == ParamRange::kAlgorithm)
      return std::get<std::optional<std::string>>(values_[i]).has_value();
  }
  return false;
}

Params ParamFlags::resolve() const {
  Params p;
  if (!configPath_.empty()) p = io::mergeConfigFile(configPath_, p);
  proto::Config flags;
  const auto* reflection = flags.GetReflection();
  const auto table = paramTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto* field = proto::Config::descriptor()->FindFieldByName(table[i].name);
    std::visit(
        [&](const auto& value) {
          if (!value) return;
          using T = typename std::decay_t<decltype(value)>::value_type;
          if constexpr (std::is_same_v<T, std::string>) {
            reflection->SetString(&flags, field, *value);
          } else if constexpr (std::is_same_v<T, double>) {
            reflection->SetDouble(&flags, field, *value);
          } else if constexpr (std::is_same_v<T, std::uint32_t>) {
            reflection->SetUInt32(&flags, field, *value);
          } else {
            // The config field is 32 bits wide even where the member is not.
            constexpr auto kMax = std::numeric_limits<std::int32_t>::max();
            if constexpr (sizeof(T) > sizeof(std::int32_t)) {
              if (*value > kMax)
                throw UsageError(flagName(table[i]) + ": at most " + std::to_string(kMax));
            }
            reflection->SetInt32(&flags, field, static_cast<std::int32_t>(*value));
          }
        },
        values_[i]);
  }
  const auto asUsage = [](const std::string& problem) {
    // A bad flag value is a usage error; name the flag, not the config field.
    std::string field = problem.substr(0, problem.find(':'));
    std::replace(field.begin(), field.end(), '_', '-');
    return UsageError("--" + field + problem.substr(field.size()));
  };
  try {
    p = io::mergeConfig(flags, p, "command line");
  } catch (const InputError& e) {
    throw asUsage(e.message());
  }
  // The merged result is what is checked: a flag may override a bad value of the file. The
  // problem is the flag's when a flag set that field (or there is no file), else the file's.
  if (const auto problem = checkParams(p)) {
    const std::string field = problem->substr(0, problem->find(':'));
    bool fromFlag = configPath_.empty();
    for (std::size_t i = 0; i < table.size(); ++i)
      if (field == table[i].name)
        fromFlag = fromFlag || std::visit([](const auto& v) { return v.has_value(); }, values_[i]);
    if (fromFlag) throw asUsage(*problem);
    throw io::configFileError(configPath_, *problem);
  }
  return p;
}

}  // namespace corca::flags
