#include "io/config_io.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "common/config/param_table.h"
#include "common/map/input_error.h"
#include "io/input_file.h"

namespace corca::io {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Reflection;

// Keeps the first syntax error with its line, so the message names file and line.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (line_ >= 0) return;
    line_ = line + 1;
    message_ = "column " + std::to_string(column + 1) + ": " + message;
  }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  int line_ = -1;
  std::string message_;
};

// The Config field of a parameter. config.proto and the table are kept in step by a unit test
// (tests/unit/param_table_test.cpp), so a missing one is a bug, not an input error.
const FieldDescriptor* configField(const ParamInfo& info) {
  const FieldDescriptor* field = proto::Config::descriptor()->FindFieldByName(info.name);
  if (!field) throw std::logic_error(std::string("config.proto has no field ") + info.name);
  return field;
}

}  // namespace

proto::Config toProto(const Params& p) {
  proto::Config c;
  for (const ParamInfo& info : paramTable()) {
    const FieldDescriptor* field = configField(info);
    const Reflection* r = c.GetReflection();
    std::visit(
        [&](auto member) {
          const auto& v = p.*member;
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Algorithm>) {
            r->SetString(&c, field, algorithmName(v));
          } else if constexpr (std::is_same_v<T, std::optional<TokenProtocol>>) {
            // Unset stays unset: which protocol that means is the runtime's (its clock's).
            if (v) r->SetString(&c, field, tokenProtocolName(*v));
          } else if constexpr (std::is_same_v<T, std::optional<double>>) {
            // Results say what the run used, not that it was left to the algorithm.
            r->SetDouble(&c, field, v ? *v : info.unset(p));
          } else if constexpr (std::is_same_v<T, double>) {
            r->SetDouble(&c, field, v);
          } else if constexpr (std::is_same_v<T, std::uint32_t>) {
            r->SetUInt32(&c, field, v);
          } else {
            r->SetInt32(&c, field, static_cast<std::int32_t>(v));
          }
        },
        info.member);
  }
  return c;
}

Params applyConfig(const proto::Config& c, Params p, const std::string& source) {
  p = mergeConfig(c, p, source);
  if (const auto problem = checkParams(p)) throw InputError(source, 0, *problem);
  return p;
}

Params mergeConfig(const proto::Config& c, Params p, const std::string& source) {
  const Reflection* r = c.GetReflection();
  for (const ParamInfo& info : paramTable()) {
    const FieldDescriptor* field = configField(info);
    if (!r->HasField(c, field)) continue;
    std::visit(
        [&](auto member) {
          auto& v = p.*member;
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Algorithm>) {
            const std::string name = r->GetString(c, field);
            const auto algo = parseAlgorithm(name);
            if (!algo) throw InputError(source, 0, "algo: unknown algorithm '" + name + "'");
            v = *algo;
          } else if constexpr (std::is_same_v<T, std::optional<TokenProtocol>>) {
            const std::string name = r->GetString(c, field);
            const auto protocol = parseTokenProtocol(name);
            if (!protocol)
              throw InputError(source, 0,
                               "token_protocol: unknown token protocol '" + name + "' (one of " +
                                   tokenProtocolNames() + ")");
            v = *protocol;
          } else if constexpr (std::is_same_v<T, std::optional<double>> ||
                               std::is_same_v<T, double>) {
            v = r->GetDouble(c, field);
          } else if constexpr (std::is_same_v<T, std::uint32_t>) {
            v = r->GetUInt32(c, field);
          } else {
            v = r->GetInt32(c, field);
          }
        },
        info.member);
  }
  return p;
}

namespace {

proto::Config parseConfigFile(const std::string& path, const std::string& text) {
  proto::Config config;
  google::protobuf::TextFormat::Parser parser;
  FirstError errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &config))
    throw InputError(path, errors.line(), errors.message());
  return config;
}

int lineSetting(const std::string& text, const std::string& field) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, field.size(), field) != 0) continue;
    // The whole field name, not a prefix of a longer one (time_horizon vs time_horizon_obst).
    const auto after = line.find_first_not_of(" \t", start + field.size());
    if (after != std::string::npos && (line[after] == ':' || line[after] == '{')) return number;
  }
  return 0;
}

}  // namespace

Params loadConfigFile(const std::string& path, const Params& base) {
  const std::string text = readInputFile(path);
  const proto::Config config = parseConfigFile(path, text);
  try {
    return applyConfig(config, base, path);
  } catch (const InputError& e) {
    // Point at the line that set the offending field.
    const std::string field = e.message().substr(0, e.message().find(':'));
    throw InputError(path, lineSetting(text, field), e.message());
  }
}

Params mergeConfigFile(const std::string& path, const Params& base) {
  const std::string text = readInputFile(path);
  try {
    return mergeConfig(parseConfigFile(path, text), base, path);
  } catch (const InputError& e) {
    if (e.line() > 0) throw;
    const std::string field = e.message().substr(0, e.message().find(':'));
    throw InputError(path, lineSetting(text, field), e.message());
  }
}

InputError configFileError(const std::string& path, const std::string& problem) {
  const std::string field = problem.substr(0, problem.find(':'));
  return InputError(path, lineSetting(readInputFile(path), field), problem);
}

}  // namespace corca::io
