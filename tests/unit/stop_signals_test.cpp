#include "io/process/stop_signals.h"

#include <gtest/gtest.h>
#include <signal.h>

#include "io/process/exit_codes.h"

namespace corca::process {
namespace {

void (*currentHandler(int signal))(int) {
  struct sigaction now {};
  ::sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

TEST(StopSignals, ASignalBecomesAStopRequestAndTheOldHandlerComesBack) {
  const auto termBefore = currentHandler(SIGTERM);
  const auto intBefore = currentHandler(SIGINT);
  {
    const StopSignals signals;
    EXPECT_EQ(StopSignals::signal(), 0);
    EXPECT_FALSE(StopSignals::stopped());
    ::raise(SIGTERM);  // delivered before raise returns, to this thread
    EXPECT_EQ(StopSignals::signal(), SIGTERM);
    EXPECT_TRUE(StopSignals::stopped());
    ::raise(SIGINT);  // the first one is what the program reports
    EXPECT_EQ(StopSignals::signal(), SIGTERM);
  }
  EXPECT_EQ(currentHandler(SIGTERM), termBefore);
  EXPECT_EQ(currentHandler(SIGINT), intBefore);
}

TEST(StopSignals, EachInstanceStartsUnstoppedAndTheProgramMayAskForAStop) {
  {
    const StopSignals first;
    StopSignals::request(SIGTERM);
  }
  const StopSignals second;
  EXPECT_FALSE(StopSignals::stopped());
  StopSignals::request(SIGINT);
  EXPECT_EQ(StopSignals::signal(), SIGINT);
}

TEST(StopSignals, IgnoredBrokenPipeIsUndoneAfterwards) {
  const auto before = currentHandler(SIGPIPE);
  {
    const IgnoredBrokenPipe ignored;
    EXPECT_EQ(currentHandler(SIGPIPE), SIG_IGN);
  }
  EXPECT_EQ(currentHandler(SIGPIPE), before);
}

TEST(ExitCodes, ASignalsExitIsTheShells) {
  EXPECT_EQ(exitBySignal(SIGINT), kExitInterrupted);
  EXPECT_EQ(kExitInterrupted, 130);
  EXPECT_EQ(exitBySignal(SIGTERM), 143);
}

}  // namespace
}  // namespace corca::process
