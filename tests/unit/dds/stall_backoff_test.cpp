// The wait before a stalled secure handshake makes a process join again
// doubles with each rejoin, up to a cap, so rejoins cannot feed a load spiral.

#include "shoal/dds/stall_backoff.hpp"

#include <gtest/gtest.h>

namespace shoal::dds {
namespace {

using std::chrono::seconds;

TEST(StallBackoff, GivenNoRejoinYetThenFiveSeconds) { EXPECT_EQ(stall_wait_after(0), seconds(5)); }

TEST(StallBackoff, GivenEachRejoinThenTheWaitDoublesUpToFortySeconds) {
  EXPECT_EQ(stall_wait_after(1), seconds(10));
  EXPECT_EQ(stall_wait_after(2), seconds(20));
  EXPECT_EQ(stall_wait_after(3), seconds(40));
  EXPECT_EQ(stall_wait_after(4), seconds(40));
  EXPECT_EQ(stall_wait_after(1000), seconds(40));
}

TEST(StallBackoff, GivenTheSecureStartTimeoutOfThirteenAgentsThenAStallIsStillRetriedThreeTimes) {
  // launch-local.sh --secure: 30 s + 3 s per robot = 69 s for 13. A handshake
  // that stalls for good is retried at 5, 15 and 35 s after the first one began.
  const auto third = stall_wait_after(0) + stall_wait_after(1) + stall_wait_after(2);
  EXPECT_EQ(third, seconds(35));
  EXPECT_LT(third, seconds(69));
}

}  // namespace
}  // namespace shoal::dds
