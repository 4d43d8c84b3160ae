// `--conf FILE` for the DDS processes (issue 23, item 2; docs/deploy.md): a service's settings
// as a Protobuf text message (io/proto/deploy.proto) instead of flags on its unit's command line.
// Each key of the conf stands for the flag of the same name and goes through that flag's own
// checks; a flag on the command line wins over the conf. Whatever is wrong with a conf is one
// line naming the file, the line and the key: a conf that cannot be read exits 2 (like any file
// flag naming a missing file), one that does not parse, holds a bad value or sets what the plan
// decides (radius, speed) exits 3.
#pragma once

#include <google/protobuf/message.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dds/robot_flags.h"

namespace corca::dds {

// The flags every process's conf brings: --conf itself and --security.
struct ConfFlags {
  std::string path;  // --conf FILE
  // --security DIR: this process's folder from `corca keys` (docs/security.md). Every file is
  // checked to be readable when the command line is parsed; the process copies it into its
  // BusOptions, whose participant then loads it.
  std::string security;
};
void addConfFlags(CLI::App& app, ConfFlags& flags);

// A conf as read: the message and the line each key is set on.
class ConfFile {
 public:
  // Throws InputError (file, line: what the parser said) for text that does not parse.
  ConfFile(std::string path, const std::string& text, google::protobuf::Message& conf);
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  // The 1-based line that sets `key`, 0 when none does.
  int lineOf(const std::string& key) const;
  // Throws InputError (file, line of key: "key: message").
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  std::string path_;
  std::string text_;
  const google::protobuf::Message* conf_;
};

// The robot interface's names (dds/robot_flags.h) as ROS 2 rules them: a bad one that the conf
// set fails at its line (ConfFile::fail); one given on the command line is left to the program.
void checkRobotConf(const ConfFile& file, const RobotFlags& robot);

struct ConfRules {
  std::string program;              // "corca-agent": the prefix of its error lines
  google::protobuf::Message* conf;  // the message the conf file holds
  // Keys a conf may not set, each with the reason.
  std::vector<std::pair<std::string, std::string>> refused;
  // Checks after the parse that the flags' own checks do not make (the robot's namespace and
  // topics): they throw through ConfFile::fail.
  std::function<void(const ConfFile&)> check;
};

// Parses the command line (app.parse) with the keys of --conf's file, if it names one, added as
// flags. Returns nullopt when the command line and conf are good; else prints the conf's one
// line and returns the exit code. The command line's own errors are CLI11's, thrown as usual.
std::optional<int> parseWithConf(CLI::App& app, int argc, const char* const* argv,
                                 const ConfFlags& flags, const ConfRules& rules);

}  // namespace corca::dds
