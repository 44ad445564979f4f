// The stop flag: set and cleared by hand, raised by SIGINT and SIGTERM once the handlers are
// installed, and a second SIGINT ends the process at once.
#include <gtest/gtest.h>

#include <csignal>

#include "train/stop_signal.h"

namespace usc {
namespace {

TEST(StopSignal, RequestAndClear) {
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
  request_stop();
  EXPECT_TRUE(stop_requested());
  request_stop();  // idempotent
  EXPECT_TRUE(stop_requested());
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
}

TEST(StopSignal, SigtermAndSigintRequestAStop) {
  install_stop_signal_handlers();
  for (int sig : {SIGTERM, SIGINT}) {
    clear_stop_request();
    std::raise(sig);  // the process lives on: the handler only sets the flag
    EXPECT_TRUE(stop_requested()) << sig;
  }
  clear_stop_request();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

TEST(StopSignalDeathTest, SecondSigintEndsTheProcess) {
  EXPECT_EXIT(
      {
        install_stop_signal_handlers();
        clear_stop_request();
        std::raise(SIGINT);
        if (!stop_requested()) std::_Exit(3);
        std::raise(SIGINT);
        std::_Exit(4);  // not reached
      },
      ::testing::KilledBySignal(SIGINT), "");
}

}  // namespace
}  // namespace usc
