// The calibration objective: success rate first, then mean escape time.

#include <gtest/gtest.h>

#include <vector>

#include "calibration_objective.hpp"

namespace shoal::study {
namespace {

TuningScore score(std::size_t successes, std::optional<double> t, std::size_t escaped = 0, std::size_t contact_free = 0) {
  TuningScore s;
  s.runs = 10;
  s.successes = successes;
  s.mean_escape_s = t;
  s.escaped = std::max(escaped, successes);
  s.contact_free = std::max(contact_free, successes);
  return s;
}

TEST(CalibrationObjective, GivenMoreSuccessesWhenRankedThenAboveWhateverTheEscapeTime) {
  EXPECT_TRUE(ranks_above(score(6, 119.0), score(5, 10.0)));
  EXPECT_FALSE(ranks_above(score(5, 10.0), score(6, 119.0)));
  EXPECT_LT(objective_value(score(6, 119.0)), objective_value(score(5, 10.0)));
  EXPECT_LT(objective_value(score(1, 5000.0)), objective_value(score(0, std::nullopt, 10, 10)));
}

TEST(CalibrationObjective, GivenEqualSuccessesWhenRankedThenTheShorterMeanEscapeIsAbove) {
  EXPECT_TRUE(ranks_above(score(5, 30.0), score(5, 40.0)));
  EXPECT_FALSE(ranks_above(score(5, 40.0), score(5, 30.0)));
  EXPECT_FALSE(ranks_above(score(5, 30.0), score(5, 30.0)));  // strict
  EXPECT_LT(objective_value(score(5, 30.0)), objective_value(score(5, 40.0)));
}

TEST(CalibrationObjective, GivenNoSuccessWhenRankedThenMoreEscapedAndContactFreeRunsAreAbove) {
  EXPECT_TRUE(ranks_above(score(0, std::nullopt, 8, 1), score(0, std::nullopt, 5, 1)));
  EXPECT_LT(objective_value(score(0, std::nullopt, 8, 1)), objective_value(score(0, std::nullopt, 5, 1)));
  EXPECT_LE(objective_value(score(0, std::nullopt)), 0.0);
}

TEST(CalibrationObjective, GivenManyScoresWhenOrderedThenTheObjectiveAgreesWithTheRanking) {
  std::vector<TuningScore> all;
  for (std::size_t s = 0; s <= 10; ++s) {
    if (s == 0) {
      for (std::size_t e = 0; e <= 10; e += 5) all.push_back(score(0, std::nullopt, e, e / 2));
    } else {
      for (double t : {5.0, 30.0, 60.0, 119.0, 1000.0}) all.push_back(score(s, t));
    }
  }
  for (const auto& a : all) {
    for (const auto& b : all) {
      if (ranks_above(a, b)) {
        EXPECT_LT(objective_value(a), objective_value(b)) << a.successes << " vs " << b.successes;
      }
    }
  }
}

TEST(CalibrationObjective, GivenRunRowsWhenScoredThenCountsAndMeanOverSuccessesOnly) {
  std::vector<RunRow> rows(4);
  rows[0].success = true;
  rows[0].escape_time_s = 30.0;
  rows[1].success = true;
  rows[1].escape_time_s = 50.0;
  rows[2].escape_time_s = 10.0;  // escaped with contacts: not in the mean
  rows[2].collisions = 3;
  rows[3].wall_contacts = 1;     // never escaped
  const auto s = score_runs(rows);
  EXPECT_EQ(s.runs, 4u);
  EXPECT_EQ(s.successes, 2u);
  ASSERT_TRUE(s.mean_escape_s);
  EXPECT_DOUBLE_EQ(*s.mean_escape_s, 40.0);
  EXPECT_EQ(s.escaped, 3u);
  EXPECT_EQ(s.contact_free, 2u);
  EXPECT_DOUBLE_EQ(objective_value(score_runs({})), 0.0);
}

}  // namespace
}  // namespace shoal::study
