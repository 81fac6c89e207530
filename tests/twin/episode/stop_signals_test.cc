#include "twin/episode/stop_signals.h"

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>
#include <string>

namespace ddp::twin {
namespace {

using Handler = void (*)(int);

// The disposition of `signo` now.
Handler HandlerOf(int signo) {
  struct sigaction now {};
  sigaction(signo, nullptr, &now);
  return now.sa_handler;
}

TEST(StopSignals, EachStopSignalOnlySetsTheFlag) {
  for (const int signo : StopSignals::kSignals) {
    const auto before = HandlerOf(signo);
    {
      const StopSignals stop;
      EXPECT_EQ(stop.received(), 0);
      EXPECT_FALSE(stop.StopReason());
      ASSERT_EQ(std::raise(signo), 0);  // without the handler: the test process ends here
      EXPECT_EQ(stop.received(), signo);
      EXPECT_EQ(stop.StopReason(), "stopped by " + StopSignals::Name(signo));
    }
    EXPECT_EQ(HandlerOf(signo), before) << "not put back: " << StopSignals::Name(signo);
  }
}

TEST(StopSignals, TheFirstSignalIsTheOneReported) {
  const StopSignals stop;
  ASSERT_EQ(std::raise(SIGINT), 0);
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_EQ(stop.received(), SIGINT);
  // the first one reset its own handler: a second Ctrl-C ends the process as it would without
  EXPECT_EQ(HandlerOf(SIGINT), SIG_DFL);
}

TEST(StopSignals, AnInheritedIgnoreStaysIgnored) {
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGHUP, &ignore, &old);  // as nohup starts a process
  {
    const StopSignals stop;
    EXPECT_EQ(HandlerOf(SIGHUP), SIG_IGN);
    ASSERT_EQ(std::raise(SIGHUP), 0);
    EXPECT_EQ(stop.received(), 0);
    EXPECT_NE(HandlerOf(SIGTERM), SIG_DFL);  // the others are still handled
  }
  EXPECT_EQ(HandlerOf(SIGHUP), SIG_IGN);
  sigaction(SIGHUP, &old, nullptr);
}

extern "C" {
static void TestOwnHandler(int) {}
}

TEST(StopSignals, PutsBackTheHandlerThatWasThere) {
  struct sigaction own {
  }, old{};
  own.sa_handler = TestOwnHandler;
  sigemptyset(&own.sa_mask);
  sigaction(SIGTERM, &own, &old);
  {
    const StopSignals stop;
    EXPECT_NE(HandlerOf(SIGTERM), &TestOwnHandler);
  }
  EXPECT_EQ(HandlerOf(SIGTERM), &TestOwnHandler);
  sigaction(SIGTERM, &old, nullptr);
}

TEST(StopSignals, OneAtATimeAndANewOneStartsClear) {
  {
    const StopSignals stop;
    EXPECT_THROW(StopSignals(), std::logic_error);
    ASSERT_EQ(std::raise(SIGTERM), 0);
  }
  const StopSignals again;
  EXPECT_EQ(again.received(), 0);
}

TEST(StopSignals, NamesTheSignals) {
  EXPECT_EQ(StopSignals::Name(SIGINT), "SIGINT");
  EXPECT_EQ(StopSignals::Name(SIGTERM), "SIGTERM");
  EXPECT_EQ(StopSignals::Name(SIGHUP), "SIGHUP");
  EXPECT_EQ(StopSignals::Name(SIGQUIT), "SIGQUIT");
  EXPECT_EQ(StopSignals::Name(SIGUSR1), "signal " + std::to_string(SIGUSR1));
}

// what code without the StopSignals at hand (a sweep's loop, the report's pool) asks
TEST(StopSignals, ThrowIfReceivedThrowsOnlyOnceASignalCame) {
  EXPECT_NO_THROW(StopSignals::ThrowIfReceived());  // none installed
  const StopSignals stop;
  EXPECT_EQ(StopSignals::Received(), 0);
  EXPECT_NO_THROW(StopSignals::ThrowIfReceived());
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_EQ(StopSignals::Received(), SIGTERM);
  try {
    StopSignals::ThrowIfReceived();
    ADD_FAILURE() << "no throw";
  } catch (const StopRequested& e) {
    EXPECT_EQ(e.signo(), SIGTERM);
    EXPECT_STREQ(e.what(), "stopped by SIGTERM");
  }
}

}  // namespace
}  // namespace ddp::twin
