// Ending a process that left participants behind: the exit code is kept and a
// thread that still logs (a left-behind participant's discovery listener)
// cannot crash it on the way out.

#include "shoal/dds/exit_without_teardown.hpp"

#include <atomic>
#include <thread>

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

namespace shoal::dds {
namespace {

[[noreturn]] void exit_while_another_thread_logs(int code) {
  spdlog::set_default_logger(spdlog::null_logger_mt("exit-test"));
  std::atomic<long> lines{0};
  // Filtered below the level, as the listener's debug lines are: each call
  // still goes through the default logger.
  std::thread listener([&] {
    for (;;) {
      spdlog::debug("participant left");
      lines.fetch_add(1, std::memory_order_relaxed);
    }
  });
  listener.detach();
  while (lines.load() < 1000) std::this_thread::yield();
  exit_without_teardown(code);
}

TEST(ExitWithoutTeardownDeathTest, GivenAThreadStillLoggingThenTheProcessEndsWithTheCodeGiven) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // spdlog::shutdown() before std::_Exit (as before) let that thread find no
  // default logger: killed by SIGSEGV, not exit 3 (in 26 of 100 exits here, so
  // 50 of them).
  for (int i = 0; i < 50; ++i) EXPECT_EXIT(exit_while_another_thread_logs(3), ::testing::ExitedWithCode(3), "");
}

TEST(ExitWithoutTeardownDeathTest, GivenExitZeroThenZero) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(exit_while_another_thread_logs(0), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace shoal::dds
