// The observer's account of its record's continuity: repeats dropped, gaps
// opened by a jump and by a run or world that ended first, outages and their
// catch-up.

#include "record_continuity.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace shoal::observer_app {
namespace {

TEST(RecordContinuity, GivenStepsInOrderThenTheRecordIsCompleteWithNothingToReport) {
  RecordContinuity c;
  for (int s = 0; s < 5; ++s) EXPECT_TRUE(c.accept(s));
  c.run_ended_at(5);
  EXPECT_TRUE(c.complete());
  EXPECT_FALSE(c.anything_to_report());
}

TEST(RecordContinuity, GivenAHistorySentAgainFromStepZeroThenTheRepeatsAreDropped) {
  RecordContinuity c;
  for (int s = 0; s < 5; ++s) c.accept(s);
  c.link_down("t", 1.0);
  c.link_up(7.5);
  for (int s = 0; s < 5; ++s) EXPECT_FALSE(c.accept(s));
  EXPECT_TRUE(c.accept(5));
  EXPECT_EQ(c.duplicates(), 5);
  ASSERT_EQ(c.outages().size(), 1u);
  EXPECT_DOUBLE_EQ(*c.outages()[0].away_s, 6.5);
  EXPECT_EQ(c.outages()[0].last_step_before, 4);
  EXPECT_EQ(c.outages()[0].caught_up_at, 5);
  EXPECT_TRUE(c.complete());
  EXPECT_TRUE(c.anything_to_report());
}

TEST(RecordContinuity, GivenAJumpOrAnEarlyEndThenTheMissingStepsAreGaps) {
  RecordContinuity c;
  c.accept(0);
  c.accept(3);  // 1-2 missing
  c.run_ended_at(6);  // 4-5 never came
  ASSERT_EQ(c.gaps().size(), 2u);
  EXPECT_EQ(c.gaps()[0].from_step, 1);
  EXPECT_EQ(c.gaps()[0].to_step, 2);
  EXPECT_EQ(c.gaps()[1].from_step, 4);
  EXPECT_EQ(c.gaps()[1].to_step, 5);
  EXPECT_FALSE(c.complete());
  const auto j = nlohmann::json::parse(to_json(c, 0.1));
  EXPECT_EQ(j["complete"], false);
  EXPECT_DOUBLE_EQ(j["gaps"][0]["from_time_s"].get<double>(), 0.1);
}

TEST(RecordContinuity, GivenAWorldNeverHeardAgainThenTheGapHasNoEnd) {
  RecordContinuity c;
  c.accept(0);
  c.link_down("t", 0.0);
  c.world_not_heard_again();
  ASSERT_EQ(c.gaps().size(), 1u);
  EXPECT_EQ(c.gaps()[0].from_step, 1);
  EXPECT_FALSE(c.gaps()[0].to_step.has_value());
  const auto j = nlohmann::json::parse(to_json(c, 0.1));
  EXPECT_TRUE(j["outages"][0]["away_s"].is_null());
  EXPECT_TRUE(j["gaps"][0]["to_step"].is_null());
}

}  // namespace
}  // namespace shoal::observer_app
