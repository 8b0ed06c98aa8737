#include "silence_watch.hpp"

#include <gtest/gtest.h>

namespace shoal::world_app {
namespace {

using Clock = SilenceWatch::Clock;
using std::chrono::milliseconds;

TEST(SilenceWatch, NoSilenceBeforeTheFirstView) {
  // The start barrier ended long ago, but no view went out yet: nobody could answer.
  SilenceWatch w(2);
  const Clock::time_point t0{};
  EXPECT_EQ(w.silent_for(0, t0 + milliseconds(5000)), Clock::duration::zero());
}

TEST(SilenceWatch, CountsFromTheFirstViewSent) {
  // The first views leave 1.5 s after the barrier: the first judgement 25 ms
  // later finds the agents silent for 25 ms, not 1.5 s.
  SilenceWatch w(2);
  const Clock::time_point barrier{};
  const auto first_view = barrier + milliseconds(1500);
  w.views_sent(0, first_view);
  EXPECT_EQ(w.silent_for(0, first_view + milliseconds(25)), milliseconds(25));
  EXPECT_EQ(w.silent_for(1, first_view + milliseconds(25)), milliseconds(25));
}

TEST(SilenceWatch, AnAnswerResetsToTheNextUnansweredView) {
  SilenceWatch w(1);
  const Clock::time_point t{};
  w.views_sent(0, t);
  w.views_sent(1, t + milliseconds(100));
  w.views_sent(2, t + milliseconds(200));
  w.answered(0, 0);  // answered step 0: silent since the view of step 1
  EXPECT_EQ(w.silent_for(0, t + milliseconds(300)), milliseconds(200));
  w.answered(0, 2);  // answered every view sent
  EXPECT_EQ(w.silent_for(0, t + milliseconds(300)), Clock::duration::zero());
  w.answered(0, 1);  // an older command changes nothing
  EXPECT_EQ(w.silent_for(0, t + milliseconds(300)), Clock::duration::zero());
  w.views_sent(3, t + milliseconds(300));
  EXPECT_EQ(w.silent_for(0, t + milliseconds(1400)), milliseconds(1100));
}

TEST(SilenceWatch, AWorldStallIsNotTheAgentsSilence) {
  // The agent answered step 4; the world then stalled 2 s before sending step 5.
  SilenceWatch w(1);
  const Clock::time_point t{};
  for (int k = 0; k < 5; ++k) w.views_sent(k, t + milliseconds(25 * k));
  w.answered(0, 4);
  w.views_sent(5, t + milliseconds(2100));
  EXPECT_EQ(w.silent_for(0, t + milliseconds(2125)), milliseconds(25));
}

TEST(SilenceWatch, ADeadAgentGrowsSilent) {
  SilenceWatch w(2);
  const Clock::time_point t{};
  for (int k = 0; k < 60; ++k) {
    w.views_sent(k, t + milliseconds(25 * k));
    w.answered(0, k);
    if (k < 20) w.answered(1, k);  // agent 1 dies after step 19
  }
  const auto now = t + milliseconds(25 * 60);
  EXPECT_EQ(w.silent_for(0, now), Clock::duration::zero());
  EXPECT_EQ(w.silent_for(1, now), milliseconds(1500 - 500));  // since the view of step 20
}

TEST(SilenceWatch, AStepsViewsAreSentOnce) {
  SilenceWatch w(1);
  const Clock::time_point t{};
  w.views_sent(0, t);
  w.views_sent(0, t + milliseconds(900));  // a second send of the same step keeps the first time
  EXPECT_EQ(w.silent_for(0, t + milliseconds(1000)), milliseconds(1000));
}

TEST(SilenceWatch, StartsAtAnyStep) {
  SilenceWatch w(1);
  const Clock::time_point t{};
  w.views_sent(7, t);
  EXPECT_EQ(w.silent_for(0, t + milliseconds(10)), milliseconds(10));
  w.answered(0, 7);
  EXPECT_EQ(w.silent_for(0, t + milliseconds(10)), Clock::duration::zero());
}

}  // namespace
}  // namespace shoal::world_app
