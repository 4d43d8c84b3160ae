// What makes a command line wrong (exit 2) in every corca program: CLI11's own parse errors, and
// requests it accepts syntactically but the program cannot serve.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "io/process/exit_codes.h"

namespace corca::flags {

// A request the command line accepts syntactically but the program cannot serve (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Prints what CLI11 has to say about a failed parse (the message, or the help it was asked for)
// and gives the exit code: 0 for --help and --version, else kExitUsage.
inline int exitAfterParse(const CLI::App& app, const CLI::ParseError& e) {
  return app.exit(e) == 0 ? kExitOk : kExitUsage;
}

// CLI11's PositiveNumber reports "not in range 0 to 1.79e308"; this says what is wanted.
inline const CLI::Validator kPositiveInteger(
    [](std::string& value) -> std::string {
      std::size_t used = 0;
      long long n = 0;
      try {
        n = std::stoll(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || used == 0 || n <= 0)
        return "must be a positive whole number, got '" + value + "'";
      return {};
    },
    "POSITIVE");

}  // namespace corca::flags
