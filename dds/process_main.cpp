#include "dds/process_main.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "common/map/input_error.h"
#include "io/process/stop_signals.h"

namespace corca::dds {

int runProcess(const std::string& program, const std::string& logLevel,
               const std::function<int(const std::atomic<bool>& stop)>& work) {
  auto logger = spdlog::stderr_color_mt(program);
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(logLevel));
  const process::StopSignals signals;
  try {
    const int code = work(process::StopSignals::stopped());
    return process::StopSignals::stopped() ? kExitInterrupted : code;
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kExitRuntime;
  }
}

void leaveNow(int code) {
  spdlog::default_logger()->flush();
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

bool canLeaveNow(const std::string& transport) {
  return transport == "udp";
}

}  // namespace corca::dds
