// What every corca DDS process does around its work: logging to stderr at the chosen level,
// SIGINT and SIGTERM turned into a stop flag (io/process/stop_signals.h) so participants are
// deleted cleanly (no leftover shared-memory segments), and errors turned into one line and the
// documented exit codes (io/process/exit_codes.h).
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "io/process/exit_codes.h"

namespace corca::dds {

// Runs `work` with the stop flag that signals set; returns its exit code or, for an exception,
// prints "<program>: error: <what>" and returns kExitInvalidInput (InputError) or kExitRuntime.
int runProcess(const std::string& program, const std::string& logLevel,
               const std::function<int(const std::atomic<bool>& stop)>& work);

// Ends the process at once, without tearing down its participant. Used once a run is over: when
// dozens of participants leave together, Fast DDS 2.9 can abort in a survivor's lease check
// (PDP::check_remote_participant_liveliness), so a finished fleet leaves without goodbyes and
// the peers forget it by lease. Over UDP nothing is left behind; with shared memory the
// participant is deleted normally instead (its segments would otherwise stay in /dev/shm), and
// so it is under a profile, which may use shared memory.
[[noreturn]] void leaveNow(int code);
bool canLeaveNow(const std::string& transport);

}  // namespace corca::dds
