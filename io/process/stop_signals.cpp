#include "io/process/stop_signals.h"

#include <signal.h>

#include <cassert>

namespace corca::process {
namespace {

std::atomic<int> gSignal{0};
std::atomic<bool> gStopped{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

bool gInstalled = false;
struct sigaction gOldInt {};
struct sigaction gOldTerm {};
struct sigaction gOldPipe {};

extern "C" void onStopSignal(int signal) {
  StopSignals::request(signal);
}

void install(int signal, void (*handler)(int), struct sigaction& old) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal, &action, &old);
}

}  // namespace

StopSignals::StopSignals() {
  assert(!gInstalled);
  gInstalled = true;
  gSignal = 0;
  gStopped = false;
  install(SIGINT, onStopSignal, gOldInt);
  install(SIGTERM, onStopSignal, gOldTerm);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &gOldInt, nullptr);
  ::sigaction(SIGTERM, &gOldTerm, nullptr);
  gInstalled = false;
}

const std::atomic<int>& StopSignals::signal() {
  return gSignal;
}

const std::atomic<bool>& StopSignals::stopped() {
  return gStopped;
}

void StopSignals::request(int signal) {
  int none = 0;
  gSignal.compare_exchange_strong(none, signal);
  gStopped = true;
}

IgnoredBrokenPipe::IgnoredBrokenPipe() {
  install(SIGPIPE, SIG_IGN, gOldPipe);
}

IgnoredBrokenPipe::~IgnoredBrokenPipe() {
  ::sigaction(SIGPIPE, &gOldPipe, nullptr);
}

}  // namespace corca::process
