#include "dds/process_conf.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/map/input_error.h"
#include "dds/robot_link.h"
#include "dds/security.h"
#include "io/process/exit_codes.h"

namespace corca::dds {
namespace {

using google::protobuf::FieldDescriptor;

// The first syntax error of a conf, with its line.
class ConfSyntaxError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (line_ > 0) return;
    line_ = line + 1;
    message_ = "column " + std::to_string(column + 1) + ": " + message;
  }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  int line_ = 0;
  std::string message_;
};

std::string flagOfKey(const std::string& key) {
  std::string flag = "--" + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

// The value of --conf on the command line, as CLI11 would take it ("--conf F" or "--conf=F").
std::optional<std::string> confOnCommandLine(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--conf" && i + 1 < argc) return std::string(argv[i + 1]);
    if (arg.rfind("--conf=", 0) == 0) return arg.substr(7);
  }
  return std::nullopt;
}

bool onCommandLine(int argc, const char* const* argv, const std::string& flag) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == flag || arg.rfind(flag + "=", 0) == 0) return true;
  }
  return false;
}

std::string confDoubleText(double value) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

// A scalar field's value as the flag's text.
std::string confValueText(const google::protobuf::Message& conf, const FieldDescriptor* field,
                          int index) {
  const auto* r = conf.GetReflection();
  const bool repeated = field->is_repeated();
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      return std::to_string(repeated ? r->GetRepeatedInt32(conf, field, index)
                                     : r->GetInt32(conf, field));
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return confDoubleText(repeated ? r->GetRepeatedDouble(conf, field, index)
                                     : r->GetDouble(conf, field));
    case FieldDescriptor::CPPTYPE_STRING:
      return repeated ? r->GetRepeatedString(conf, field, index) : r->GetString(conf, field);
    case FieldDescriptor::CPPTYPE_BOOL:
      return (repeated ? r->GetRepeatedBool(conf, field, index) : r->GetBool(conf, field))
                 ? "true"
                 : "false";
    default:
      throw std::logic_error("deploy.proto: field " + field->name() + " has no flag type");
  }
}

// Where a CLI11 error about a flag from the conf names it: "--domain: Value 300 not in range"
// or "... for --domain"; the longest flag that appears as a whole word.
std::optional<std::string> confFlagNamed(const std::string& what,
                                         const std::vector<std::string>& flags) {
  std::optional<std::string> best;
  for (const std::string& flag : flags) {
    for (auto at = what.find(flag); at != std::string::npos; at = what.find(flag, at + 1)) {
      const auto end = at + flag.size();
      const bool whole =
          end == what.size() || !(std::isalnum(static_cast<unsigned char>(what[end])) ||
                                  what[end] == '-' || what[end] == '_');
      if (whole && (!best || flag.size() > best->size())) best = flag;
    }
  }
  return best;
}

// CLI11's text without the flag it names first ("--domain: Value ..." -> "Value ...").
std::string confWithoutFlag(std::string what, const std::string& flag) {
  if (what.rfind(flag + ": ", 0) == 0) what = what.substr(flag.size() + 2);
  if (const auto nl = what.find('\n'); nl != std::string::npos) what = what.substr(0, nl);
  return what;
}

// A security folder that lacks a file stops the process here, before it joins (docs/security.md).
std::optional<int> checkSecurity(const std::string& program, const ConfFlags& flags) {
  if (flags.security.empty()) return std::nullopt;
  try {
    security::checkSecurityFolder(flags.security);
  } catch (const security::SecurityFileError& e) {
    std::cerr << program << ": usage error: --security: " << e.what() << "\n";
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace

void addConfFlags(CLI::App& app, ConfFlags& flags) {
  app.add_option("--conf", flags.path,
                 "Read the process's settings from FILE, Protobuf text with one key per flag "
                 "(docs/deploy.md); flags on the command line win");
  app.add_option("--security", flags.security,
                 "DDS-Security: this process's folder from `corca keys` (docs/security.md)")
      ->check(CLI::ExistingDirectory);
}

ConfFile::ConfFile(std::string path, const std::string& text, google::protobuf::Message& conf)
    : path_(std::move(path)), text_(text), conf_(&conf) {
  google::protobuf::TextFormat::Parser parser;
  ConfSyntaxError errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text_, &conf))
    throw InputError(path_, errors.line(), errors.message());
}

bool ConfFile::has(const std::string& key) const {
  const FieldDescriptor* field = conf_->GetDescriptor()->FindFieldByName(key);
  if (!field) return false;
  const auto* r = conf_->GetReflection();
  return field->is_repeated() ? r->FieldSize(*conf_, field) > 0 : r->HasField(*conf_, field);
}

int ConfFile::lineOf(const std::string& key) const {
  std::istringstream lines(text_);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, key.size(), key) != 0) continue;
    // The whole key, not the start of a longer one (lease_s against lease_seconds).
    const auto after = line.find_first_not_of(" \t", start + key.size());
    if (after != std::string::npos && line[after] == ':') return number;
  }
  return 0;
}

void ConfFile::fail(const std::string& key, const std::string& message) const {
  throw InputError(path_, lineOf(key), key + ": " + message);
}

std::optional<int> parseWithConf(CLI::App& app, int argc, const char* const* argv,
                                 const ConfFlags& flags, const ConfRules& rules) {
  const auto path = confOnCommandLine(argc, argv);
  if (!path) {
    app.parse(argc, argv);
    return checkSecurity(rules.program, flags);
  }
  std::vector<std::string> args(argv, argv + argc);
  std::vector<std::string> fromConf;  // the flags the conf added
  std::optional<ConfFile> file;
  try {
    std::ifstream in(*path);
    if (!in) {
      std::cerr << rules.program << ": usage error: --conf: " << *path << ": cannot read file\n";
      return kExitUsage;
    }
    std::stringstream text;
    text << in.rdbuf();
    file.emplace(*path, text.str(), *rules.conf);
    for (const auto& [key, why] : rules.refused) {
      if (file->has(key)) file->fail(key, why);
    }
    std::vector<const FieldDescriptor*> fields;
    rules.conf->GetReflection()->ListFields(*rules.conf, &fields);
    for (const FieldDescriptor* field : fields) {
      const std::string flag = flagOfKey(field->name());
      if (onCommandLine(argc, argv, flag)) continue;
      if (!app.get_option_no_throw(flag))
        throw std::logic_error("deploy.proto: key " + field->name() + " has no flag " + flag);
      if (field->cpp_type() == FieldDescriptor::CPPTYPE_BOOL) {
        // A flag is on or left at its default (off).
        if (!rules.conf->GetReflection()->GetBool(*rules.conf, field)) continue;
        args.push_back(flag);
      } else if (field->is_repeated()) {
        std::string joined;
        const int n = rules.conf->GetReflection()->FieldSize(*rules.conf, field);
        for (int i = 0; i < n; ++i) joined += (i ? "," : "") + confValueText(*rules.conf, field, i);
        args.push_back(flag + "=" + joined);
      } else {
        args.push_back(flag + "=" + confValueText(*rules.conf, field, 0));
      }
      fromConf.push_back(flag);
    }
  } catch (const InputError& e) {
    std::cerr << rules.program << ": error: " << e.what() << "\n";
    return kExitInvalidInput;
  }

  std::vector<const char*> pointers;
  for (const std::string& arg : args) pointers.push_back(arg.c_str());
  try {
    app.parse(static_cast<int>(pointers.size()), pointers.data());
  } catch (const CLI::ParseError& e) {
    // A value from the conf that its flag refuses is the conf's error: named by file and line.
    if (dynamic_cast<const CLI::RequiredError*>(&e)) {
      // A flag the process needs that neither the conf nor the command line gives, named by the
      // conf's key when the conf has one for it.
      std::vector<std::string> keys;
      const auto* descriptor = rules.conf->GetDescriptor();
      for (int i = 0; i < descriptor->field_count(); ++i)
        keys.push_back(flagOfKey(descriptor->field(i)->name()));
      const auto missing = confFlagNamed(e.what(), keys);
      if (!missing) throw;
      std::string key = missing->substr(2);
      std::replace(key.begin(), key.end(), '-', '_');
      std::cerr << rules.program << ": error: "
                << InputError(file->path(), 0,
                              key + ": missing: the conf must set it (or the command line give " +
                                  *missing + ")")
                       .what()
                << "\n";
      return kExitInvalidInput;
    }
    const auto flag = e.get_exit_code() == 0 ? std::nullopt : confFlagNamed(e.what(), fromConf);
    if (!flag) throw;
    const std::string key = flag->substr(2);
    std::string name = key;
    std::replace(name.begin(), name.end(), '-', '_');
    std::cerr << rules.program << ": error: "
              << InputError(file->path(), file->lineOf(name),
                            name + ": " + confWithoutFlag(e.what(), *flag))
                     .what()
              << "\n";
    return kExitInvalidInput;
  }
  try {
    if (rules.check) rules.check(*file);
  } catch (const InputError& e) {
    std::cerr << rules.program << ": error: " << e.what() << "\n";
    return kExitInvalidInput;
  }
  return checkSecurity(rules.program, flags);
}

void checkRobotConf(const ConfFile& file, const RobotFlags& robot) {
  try {
    interfaceOf(robot, 0);
  } catch (const BadRobotInterface& e) {
    // The conf's key is the flag's name (--cmd-topic is cmd_topic).
    if (e.parameter().rfind("--", 0) != 0) return;  // the program says it
    std::string key = e.parameter().substr(2);
    std::replace(key.begin(), key.end(), '-', '_');
    if (file.has(key)) file.fail(key, e.problem());
  }
}

}  // namespace corca::dds
