#include "dds/process_main.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "common/map/input_error.h"

namespace corca::dds {
namespace {

std::atomic<bool> stopRequested{false};

extern "C" void requestStop(int) {
  stopRequested.store(true);
}

}  // namespace

int runProcess(const std::string& program, const std::string& logLevel,
               const std::function<int(const std::atomic<bool>& stop)>& work) {
  auto logger = spdlog::stderr_color_mt(program);
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(logLevel));
  struct sigaction action {};
  action.sa_handler = requestStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  try {
    const int code = work(stopRequested);
    return stopRequested ? kExitInterrupted : code;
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
