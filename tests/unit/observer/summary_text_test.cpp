// The summary lines and summary.json read back (what launch-local.sh prints
// through shoal-observer --print-summary).

#include <gtest/gtest.h>

#include <string>

#include "shoal/observer/metrics.hpp"
#include "shoal/observer/run_reader.hpp"
#include "shoal/observer/summary_text.hpp"

namespace shoal::observer {
namespace {

Summary example() {
  Summary s;
  s.success = false;
  s.end_reason = "t_max";
  s.escape_time_s = 41.25;
  s.energy_kj = 3.504;
  s.collisions = 3;
  s.robot_collisions = 1;
  s.obstacle_collisions = 2;
  s.lost_members = 2;
  s.agent_losses = {{4, 10.5, 12.0}, {7, 20.0, std::nullopt}};
  s.min_separation_m = 0.456;
  s.min_clearance_m = 1.194;
  s.path_length_m = {{1, 30.5}, {12, 44.25}};
  s.steps = 465;
  s.seed = 7;
  s.params_sha256 = "ab12";
  s.method = "shoal";
  s.scenario = "static";
  s.version = "0.1.0";
  return s;
}

TEST(SummaryText, GivenASummaryThenTheLinesShoalSimPrints) {
  EXPECT_EQ(format_summary(example(), "runs/x"),
            "shoal run: static (shoal), 465 steps, ended by t_max\n"
            "  success          no\n"
            "  escape time      41.2 s\n"
            "  energy           3.50 kJ\n"
            "  collisions       3 (robot 1, obstacle 2, wall 0)\n"
            "  lost members     2\n"
            "  min separation   0.46 m, min clearance 1.19 m\n"
            "  run directory    runs/x\n");
  Summary never = example();
  never.escape_time_s.reset();
  EXPECT_NE(format_summary(never, "d").find("  escape time      not escaped\n"), std::string::npos);
}

TEST(SummaryText, GivenSummaryJsonWhenReadBackThenEveryFieldAndTheSameLines) {
  const Summary s = example();
  const Summary back = summary_from_json(to_json(s));
  EXPECT_EQ(to_json(back), to_json(s));
  EXPECT_EQ(format_summary(back, "d"), format_summary(s, "d"));
  ASSERT_EQ(back.agent_losses.size(), 2u);
  EXPECT_FALSE(back.agent_losses[1].rejoined_time_s.has_value());
  EXPECT_EQ(back.path_length_m.at(12), 44.25);
}

TEST(SummaryText, GivenABrokenSummaryJsonThenRunReadErrorNamesSourceAndField) {
  std::string text = to_json(example());
  const auto at = text.find("  \"energy_kj\"");
  const std::string without_energy = text.substr(0, at) + text.substr(text.find('\n', at) + 1);
  try {
    summary_from_json(without_energy, "run/summary.json");
    FAIL() << "no exception";
  } catch (const RunReadError& e) {
    EXPECT_STREQ(e.what(), "run/summary.json: energy_kj: missing");
  }
  EXPECT_THROW(summary_from_json("{\"success\": ", "s"), RunReadError);
  EXPECT_THROW(summary_from_json("[1, 2]", "s"), RunReadError);
  text.replace(text.find("\"steps\": 465"), 12, "\"steps\": \"465\"");
  EXPECT_THROW(summary_from_json(text, "s"), RunReadError);
}

}  // namespace
}  // namespace shoal::observer
