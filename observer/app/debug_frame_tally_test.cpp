#include "debug_frame_tally.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace shoal::observer_app {
namespace {

TEST(DebugFrameTally, AllFramesInIsComplete) {
  DebugFrameTally t({1, 2});
  for (const std::uint32_t id : {1U, 2U}) {
    t.writer_matched(id);
    for (int k = 0; k < 100; k += 10) t.recorded(id, k);
  }
  const auto r = t.report(100);  // steps 0..99: frames at 0, 10, .., 90
  ASSERT_TRUE(r.period.has_value());
  EXPECT_EQ(*r.period, 10);
  EXPECT_EQ(r.missing, 0);
  EXPECT_EQ(r.robots[0].expected, 10);
  EXPECT_EQ(nlohmann::json::parse(to_json(r))["complete"], true);
}

TEST(DebugFrameTally, ARobotWhoseFramesNeverArrivedIsMissingThemAll) {
  DebugFrameTally t({1, 2, 3});
  for (const std::uint32_t id : {1U, 2U}) {
    t.writer_matched(id);
    for (int k = 0; k < 50; k += 5) t.recorded(id, k);
  }
  const auto r = t.report(50);
  EXPECT_EQ(r.robots[2].robot, 3U);
  EXPECT_FALSE(r.robots[2].writer_matched);
  EXPECT_EQ(r.robots[2].frames, 0);
  EXPECT_EQ(r.robots[2].missing, 10);
  EXPECT_EQ(r.missing, 10);
  const auto j = nlohmann::json::parse(to_json(r));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["robots"][2]["missing"], 10);
}

TEST(DebugFrameTally, AGapInTheMiddleIsCounted) {
  DebugFrameTally t({1});
  t.writer_matched(1);
  for (const int k : {0, 2, 4, 10, 12}) t.recorded(1, k);  // 6 and 8 missing
  const auto r = t.report(13);
  EXPECT_EQ(*r.period, 2);
  EXPECT_EQ(r.robots[0].expected, 7);
  EXPECT_EQ(r.robots[0].missing, 2);
}

TEST(DebugFrameTally, FramesAreDueFromARobotsFirstFrame) {
  // Robot 1 has its map at step 0, robot 2 from step 10 on, robot 3 sent nothing.
  DebugFrameTally t({1, 2, 3});
  for (int k = 0; k < 50; k += 10) t.recorded(1, k);
  for (int k = 10; k < 40; k += 10) t.recorded(2, k);  // 40 is missing
  const auto r = t.report(50);
  EXPECT_EQ(r.robots[0].expected, 5);
  EXPECT_EQ(r.robots[0].missing, 0);
  EXPECT_EQ(r.robots[1].expected, 4);  // 10, 20, 30, 40
  EXPECT_EQ(r.robots[1].missing, 1);
  EXPECT_EQ(r.robots[2].expected, 5);  // from step 0, robot 1's first
  EXPECT_EQ(r.robots[2].missing, 5);
}

TEST(DebugFrameTally, RefusedFramesAreCountedNotRecorded) {
  DebugFrameTally t({3});
  t.writer_matched(3);
  t.refused(3);
  t.refused(3);
  const auto r = t.report(10);
  EXPECT_EQ(r.robots[0].refused, 2);
  EXPECT_EQ(r.robots[0].frames, 0);
  EXPECT_FALSE(r.period.has_value());  // no frame recorded: the period is unknown
  EXPECT_EQ(nlohmann::json::parse(to_json(r))["complete"], false);
}

TEST(DebugFrameTally, NoDebugAtAllIsNotReported) {
  DebugFrameTally t({1, 2});
  EXPECT_FALSE(t.report(100).any);
}

}  // namespace
}  // namespace shoal::observer_app
