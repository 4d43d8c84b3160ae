// The exit codes of `corca` and of the three DDS processes; what each means for the user is in
// docs/cli.md (Exit codes).
#pragma once

namespace corca {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInvalidInput = 3;
inline constexpr int kExitRuntime = 4;
// The shell's convention for a process ended by a signal: 128 + its number.
inline constexpr int exitBySignal(int signal) {
  return 128 + signal;
}
// SIGINT's; also what a process stopped by SIGTERM returns where it does not tell them apart.
inline constexpr int kExitInterrupted = exitBySignal(2);

}  // namespace corca
