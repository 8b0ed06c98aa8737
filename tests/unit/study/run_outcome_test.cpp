// The words of shoal-study's progress: a run without success is not an error.

#include <gtest/gtest.h>

#include "run_executor.hpp"

namespace shoal::study {
namespace {

TEST(RunOutcome, GivenASuccessfulRunThenEscapeTimeAndEnergy) {
  RunRow r;
  r.success = true;
  r.escape_time_s = 52.14;
  r.energy_kj = 4.931;
  EXPECT_EQ(outcome_text(r), "success, escape 52.1 s, 4.93 kJ");
}

TEST(RunOutcome, GivenACompletedRunWithoutSuccessThenNoSuccessAndEveryReason) {
  RunRow r;
  r.success = false;
  r.collisions = 2;
  r.lost_members = 3;
  EXPECT_EQ(outcome_text(r), "no success: never escaped, 2 collisions, 3 lost");
  r.escape_time_s = 40.0;
  r.lost_members = 0;
  EXPECT_EQ(outcome_text(r), "no success: 2 collisions");
  r.collisions = 1;
  EXPECT_EQ(outcome_text(r), "no success: 1 collision");
  EXPECT_EQ(outcome_text(r).find("fail"), std::string::npos);
  EXPECT_EQ(outcome_text(r).find("error"), std::string::npos);
}

TEST(RunOutcome, GivenABatchThenTheTotalsCountErrorsNotRunsWithoutSuccess) {
  ExecReport report;
  report.executed = 38;
  report.reused = 2;
  report.errors = {"runs/a: boom"};
  report.wall_s = 12.34;
  RunRow no_success;
  no_success.success = false;
  report.rows = {no_success};  // a run without success is a row, not an error
  EXPECT_EQ(totals_text(41, report), "41 runs: executed 38, reused 2, errors 1 (12.3 s)");
}

}  // namespace
}  // namespace shoal::study
