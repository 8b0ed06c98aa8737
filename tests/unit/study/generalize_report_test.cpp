// The generalization report on hand-made cells: the seed sets stay apart,
// one cause per failed run in the stated order, the summary table has a row
// per family and a column per method, and the JSON carries the header.

#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <string>

#include "generalize_command.hpp"
#include "generalize_report.hpp"
#include "seed_sets.hpp"
#include "shoal/agent/controller.hpp"

namespace shoal::study {
namespace {

RunRow failed_row() {
  RunRow r;
  r.success = false;
  r.complete = true;
  r.escape_time_s = 50.0;
  return r;
}

TEST(SeedSets, GivenEitherSetThenItsSeedsNeverMeetTheOther) {
  EXPECT_EQ(seed_set_from_string("tuning"), SeedSet::Tuning);
  EXPECT_EQ(seed_set_from_string("evaluation"), SeedSet::Evaluation);
  EXPECT_FALSE(seed_set_from_string("all"));
  EXPECT_EQ(first_seed(SeedSet::Tuning), 100001U);
  EXPECT_EQ(first_seed(SeedSet::Evaluation), 900001U);
  // the largest tuning run ends before the evaluation set starts
  EXPECT_LT(first_seed(SeedSet::Tuning) + kMaxSeedSetCases - 1, first_seed(SeedSet::Evaluation));
  // and both are clear of the paper's and earlier tuning seeds (up to 5200)
  EXPECT_GT(first_seed(SeedSet::Tuning), 5200U);
  EXPECT_EQ(to_string(SeedSet::Evaluation), "evaluation");
}

TEST(PrimaryCause, GivenSeveralCausesThenTheFirstInOrderCounts) {
  RunRow ok;
  ok.success = true;
  const auto none = primary_cause(ok);
  EXPECT_EQ(none.collision + none.lost_members + none.never_escaped + none.incomplete + none.other, 0U);

  RunRow r = failed_row();
  r.robot_collisions = 1;
  r.lost_members = 2;
  r.escape_time_s.reset();
  EXPECT_EQ(primary_cause(r).collision, 1U);
  r.robot_collisions = 0;
  EXPECT_EQ(primary_cause(r).lost_members, 1U);
  r.lost_members = 0;
  EXPECT_EQ(primary_cause(r).never_escaped, 1U);
  r.complete = false;
  EXPECT_EQ(primary_cause(r).incomplete, 1U);
  RunRow odd = failed_row();  // escaped, no contact, none lost, yet not a success
  EXPECT_EQ(primary_cause(odd).other, 1U);
  odd.obstacle_collisions = 1;
  EXPECT_EQ(primary_cause(odd).collision, 1U);
}

TEST(UnsensedThreats, GivenAThreatNoRobotCameNearThenItCountsAndOnlyOnceItHasAppeared) {
  observer::RunRecord run;
  run.info.sensing_range = 8.0;
  // the robot waits at x = 5 m, creeps to 7 m and ends at 13 m (t = 2 s)
  run.info.threats = {{0.0, 0.0, 0.0},     // 5 m from it: sensed
                      {30.0, 0.0, 1.0},    // 17 m or more from t = 1 s on: never sensed
                      {20.0, 0.0, 1.5},    // 13-15 m at first, 7 m at the end: sensed late
                      {5.0, 0.0, 100.0}};  // appears after the run ended
  for (int k = 0; k <= 20; ++k) {
    WorldState st;
    st.time_s = 0.1 * k;
    RobotState r;
    r.x = k < 20 ? 5.0 + 0.5 * (k > 15 ? k - 15 : 0) : 13.0;
    r.y = 0.0;
    st.robots.push_back(r);
    run.states.push_back(st);
  }
  EXPECT_EQ(unsensed_threats(run), 1);
  run.info.threats.pop_back();
  run.info.threats[1].x = 15.0;  // now 2 m from the robot at the end: sensed
  EXPECT_EQ(unsensed_threats(run), 0);
}

GeneralizeHeader header() {
  GeneralizeHeader h;
  h.seeds = SeedSet::Tuning;
  h.cases = 20;
  h.families = {"clutter", "swarm-size"};
  h.methods = {"proposed", "zhao"};
  h.params_source = "built-in defaults";
  h.params_sha256 = "abc123";
  h.engine = "feed01";
  h.version = "0.1.0";
  return h;
}

std::vector<GeneralizeCell> cells() {
  std::vector<GeneralizeCell> out;
  for (const auto* f : {"clutter", "swarm-size"}) {
    for (const auto* m : {"proposed", "zhao"}) {
      GeneralizeCell c;
      c.family = f;
      c.method = m;
      c.stats.runs = 20;
      c.stats.successes = std::string(m) == "zhao" ? 15 : 19;
      c.stats.success_rate = c.stats.successes / 20.0;
      c.stats.success_ci = wilson_interval(c.stats.successes, 20);
      c.causes.never_escaped = 20 - c.stats.successes;
      for (std::size_t k = 0; k < c.causes.never_escaped; ++k) c.failed_cases.push_back(fmt::format("{}-10000{}", f, k + 1));
      out.push_back(c);
    }
  }
  return out;
}

TEST(GeneralizeReport, GivenTwoFamiliesAndTwoMethodsThenTheSummaryHasTheirRowsAndTheHeaderTheSeedSet) {
  const std::string md = generalize_document(header(), cells()).markdown();
  EXPECT_NE(md.find("# Generalization study: tuning seeds"), std::string::npos);
  EXPECT_NE(md.find("case seeds 100001–100020"), std::string::npos);
  EXPECT_NE(md.find("`feed01`"), std::string::npos);
  EXPECT_NE(md.find("`abc123`"), std::string::npos);
  EXPECT_NE(md.find("| family | proposed | zhao |"), std::string::npos);
  // 19/20 -> Wilson 76-99 %, 15/20 -> 53-89 %
  EXPECT_NE(md.find("| clutter | 19/20 (76–99 %) | 15/20 (53–89 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| all families | 38/40 (83–99 %) | 30/40 (60–86 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("## swarm-size"), std::string::npos);
  EXPECT_NE(md.find("zhao: swarm-size-100001, "), std::string::npos);
  EXPECT_NE(md.find("--seeds tuning --cases 20 --families clutter,swarm-size --methods proposed,zhao"), std::string::npos);
  auto eval = header();
  eval.seeds = SeedSet::Evaluation;
  const std::string md2 = generalize_document(eval, cells()).markdown();
  EXPECT_NE(md2.find("case seeds 900001–900020"), std::string::npos);
  EXPECT_NE(md2.find("the ones to report"), std::string::npos);
}

TEST(GeneralizeReport, GivenCellsThenTheJsonHoldsOneResultEachWithItsInterval) {
  const auto j = nlohmann::json::parse(generalize_json(header(), cells()));
  EXPECT_EQ(j["seed_set"], "tuning");
  EXPECT_EQ(j["first_seed"], 100001);
  EXPECT_EQ(j["engine"], "feed01");
  EXPECT_EQ(j["params_sha256"], "abc123");
  ASSERT_EQ(j["results"].size(), 4U);
  const auto& r = j["results"][1];
  EXPECT_EQ(r["family"], "clutter");
  EXPECT_EQ(r["method"], "zhao");
  EXPECT_EQ(r["successes"], 15);
  EXPECT_EQ(r["causes"]["never_escaped"], 5);
  EXPECT_NEAR(r["wilson95"][0].get<double>(), wilson_interval(15, 20).lo, 1e-12);
  EXPECT_EQ(r["failed_cases"].size(), 5U);
}

TEST(LibraryMethods, GivenTheAgentLibraryThenEveryMethodItNamesParses) {
  const std::string list = library_methods();
  EXPECT_EQ(list.find(' '), std::string::npos);
  std::size_t n = 0, start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    EXPECT_TRUE(agent::method_from_string(list.substr(start, comma - start))) << list.substr(start, comma - start);
    ++n;
    start = comma + 1;
  }
  EXPECT_GE(n, 2U);
}

}  // namespace
}  // namespace shoal::study
