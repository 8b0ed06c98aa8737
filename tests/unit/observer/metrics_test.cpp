// Metrics on hand-built runs: escape time, collisions, lost members,
// separation, clearance, path length, energy, success and summary.json.
#include "shoal/observer/metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_record_builder.hpp"

namespace shoal::observer {
namespace {

using test::RunRecordBuilder;

/// Two robots side by side 3 m apart, far from the threat at (0, 0).
RunRecordBuilder two_robots() { return RunRecordBuilder().robots({1, 2}).threat(0.0, 0.0); }
RunRecordBuilder& pair_state(RunRecordBuilder& b, bool escaped, double speed = 0.0) {
  return b.state(escaped).robot(1, 50.0, 50.0, speed).robot(2, 53.0, 50.0, speed);
}

TEST(EscapeTime, GivenEscapedStatesWithAnInterruption_WhenSummarised_ThenItIsTheStartOfTheFinalUninterruptedRun) {
  RunRecordBuilder b = two_robots();
  for (const bool e : {false, false, true, false, true, true}) pair_state(b, e);
  const Summary s = compute_summary(b.build());
  ASSERT_TRUE(s.escape_time_s.has_value());
  EXPECT_DOUBLE_EQ(*s.escape_time_s, 0.4);
  EXPECT_TRUE(s.success);
  EXPECT_EQ(s.steps, 6);
}

TEST(EscapeTime, GivenARunThatNeverEscapes_WhenSummarised_ThenThereIsNoEscapeTimeAndNoSuccess) {
  RunRecordBuilder b = two_robots();
  for (int k = 0; k < 4; ++k) pair_state(b, false);
  const Summary s = compute_summary(b.build());
  EXPECT_FALSE(s.escape_time_s.has_value());
  EXPECT_FALSE(s.success);
}

TEST(EscapeTime, GivenARunThatEscapedButLostItAtTheEnd_WhenSummarised_ThenThereIsNoEscapeTime) {
  RunRecordBuilder b = two_robots();
  for (const bool e : {true, true, false}) pair_state(b, e);
  EXPECT_FALSE(compute_summary(b.build()).escape_time_s.has_value());
}

TEST(Collisions, GivenContactEvents_WhenSummarised_ThenEachKindIsCountedAndTheTotalFailsTheRun) {
  RunRecordBuilder b = two_robots();
  pair_state(b, true).event(EventKind::RobotCollision, 1, 2).event(EventKind::WallContact, 2);
  pair_state(b, true).event(EventKind::ObstacleCollision, 1, 0).event(EventKind::RobotCollision, 1, 2);
  pair_state(b, true).event(EventKind::CommandClamped, 1).event(EventKind::ThreatAppeared, 0);  // not contacts
  const Summary s = compute_summary(b.build());
  EXPECT_EQ(s.robot_collisions, 2);
  EXPECT_EQ(s.obstacle_collisions, 1);
  EXPECT_EQ(s.wall_contacts, 1);
  EXPECT_EQ(s.collisions, 4);
  EXPECT_TRUE(s.escape_time_s.has_value());
  EXPECT_FALSE(s.success);
}

TEST(LostMembers, GivenARobotOutOfSensingRangeOfTheFrontAndOneTheWorldLost_WhenSummarised_ThenBothAreLost) {
  // front: robots 1-2-3 chained within R_s = 8, farthest from the threat;
  // robot 4 is 20 m from anyone; robot 5 is next to the front but lost
  RunRecordBuilder b = RunRecordBuilder().robots({1, 2, 3, 4, 5}).threat(0.0, 0.0);
  b.state(true)
      .robot(1, 80.0, 80.0)
      .robot(2, 74.0, 80.0)
      .robot(3, 67.0, 80.0)
      .robot(4, 40.0, 40.0)
      .robot(5, 81.0, 80.0, 0.0, Mode::Follow, RobotStatus::Lost);
  const Summary s = compute_summary(b.build());
  EXPECT_EQ(s.lost_members, 2);
  EXPECT_FALSE(s.success);
}

TEST(LostMembers, GivenAConnectedSwarm_WhenSummarised_ThenNoneIsLostEvenIfItWasApartEarlier) {
  RunRecordBuilder b = RunRecordBuilder().robots({1, 2}).threat(0.0, 0.0);
  b.state(false).robot(1, 10.0, 10.0).robot(2, 60.0, 60.0);  // apart early on
  b.state(true).robot(1, 58.0, 60.0).robot(2, 60.0, 60.0);   // together at the end
  EXPECT_EQ(compute_summary(b.build()).lost_members, 0);
}

TEST(AgentLosses, GivenALossThatRejoinedAndOneThatDidNot_WhenSummarised_ThenBothSpellsAreKeptAndOnlyTheSecondIsLost) {
  RunRecordBuilder b = RunRecordBuilder().robots({1, 2}).threat(0.0, 0.0);
  pair_state(b, false).event(EventKind::AgentLost, 2);
  pair_state(b, false).event(EventKind::AgentRejoined, 2);
  pair_state(b, false).event(EventKind::AgentLost, 1);
  pair_state(b, true);
  const Summary s = compute_summary(b.build());
  ASSERT_EQ(s.agent_losses.size(), 2U);
  EXPECT_EQ(s.agent_losses[0].robot, 2U);
  EXPECT_DOUBLE_EQ(s.agent_losses[0].lost_time_s, 0.0);
  ASSERT_TRUE(s.agent_losses[0].rejoined_time_s.has_value());
  EXPECT_DOUBLE_EQ(*s.agent_losses[0].rejoined_time_s, 0.1);
  EXPECT_EQ(s.agent_losses[1].robot, 1U);
  EXPECT_FALSE(s.agent_losses[1].rejoined_time_s.has_value());
  const auto j = nlohmann::json::parse(to_json(s));
  EXPECT_EQ(j["agents_lost"], nlohmann::json::array({1}));
  EXPECT_EQ(j["agent_losses"].size(), 2U);
  EXPECT_TRUE(j["agent_losses"][1]["rejoined_time_s"].is_null());
}

TEST(AgentLosses, GivenNoLoss_WhenWritten_ThenSummaryJsonHasNoLossKeys) {
  RunRecordBuilder b = two_robots();
  pair_state(b, true);
  const auto j = nlohmann::json::parse(to_json(compute_summary(b.build())));
  EXPECT_FALSE(j.contains("agent_losses"));
  EXPECT_FALSE(j.contains("agents_lost"));
}

TEST(Separation, GivenPositionsOverSteps_WhenSummarised_ThenTheMinimumCentreDistanceOverAllStepsIsReported) {
  RunRecordBuilder b = RunRecordBuilder().robots({1, 2, 3}).threat(0.0, 0.0);
  b.state(false).robot(1, 50.0, 50.0).robot(2, 53.0, 50.0).robot(3, 50.0, 55.0);
  b.state(false).robot(1, 50.0, 50.0).robot(2, 50.9, 51.2).robot(3, 50.0, 55.0);  // 1.5
  b.state(true).robot(1, 50.0, 50.0).robot(2, 52.0, 50.0).robot(3, 50.0, 53.0);
  EXPECT_NEAR(compute_summary(b.build()).min_separation_m, 1.5, 1e-12);
}

TEST(Clearance, GivenStaticAndMovingObstacles_WhenSummarised_ThenTheSmallestSurfaceToSurfaceDistanceIsReported) {
  RunRecordBuilder b = RunRecordBuilder().robots({1}).threat(0.0, 0.0).obstacle(10.0, 10.0, 1.0).obstacle(30.0, 30.0, 2.0, -1.0, 0.0);
  b.state(false).robot(1, 13.0, 10.0).moving_obstacle(1, 30.0, 30.0);  // static: 3 - 1 - 0.2 = 1.8
  b.state(false).robot(1, 20.0, 20.0).moving_obstacle(1, 20.0, 23.5);  // moving, now here: 3.5 - 2 - 0.2 = 1.3
  EXPECT_NEAR(compute_summary(b.build()).min_clearance_m, 1.3, 1e-12);
}

TEST(Clearance, GivenABoxAndAWall_WhenSummarised_ThenClearanceIsMeasuredToTheirTrueSurfaces) {
  ObstacleInfo box;  // [10, 14] x [10, 12], moving
  box.shape = ShapeKind::Polygon;
  box.x = 12.0;
  box.y = 11.0;
  box.points = {{-2, -1}, {2, -1}, {2, 1}, {-2, 1}};
  box.vx = 1.0;
  ObstacleInfo wall;  // from (30, 0) to (30, 20), 1 m thick
  wall.shape = ShapeKind::Wall;
  wall.x = 30.0;
  wall.y = 10.0;
  wall.radius = 0.5;
  wall.points = {{0, -10}, {0, 10}};
  RunRecordBuilder b = RunRecordBuilder().robots({1, 2}).threat(0.0, 0.0).obstacle(box).obstacle(wall);
  // under the box's edge between where its old 1 m circles bulged: 0.7 - 0.2 = 0.5 to the true edge
  b.state(false).robot(1, 13.0, 9.3).robot(2, 28.0, 5.0).moving_obstacle(0, 12.0, 11.0);
  // the box moved 5 m right: the robot is (0.3, 0.36) off its lower left corner; the wall side stays 1.5 m off
  b.state(false).robot(1, 14.7, 9.64).robot(2, 28.0, 5.0).moving_obstacle(0, 17.0, 11.0);
  const double corner = std::hypot(0.3, 0.36) - 0.2;
  EXPECT_NEAR(compute_summary(b.build()).min_clearance_m, std::min(0.5, corner), 1e-12);
}

TEST(PathLength, GivenARobotMoving_WhenSummarised_ThenItsPathIsTheSumOfStepDistances) {
  RunRecordBuilder b = RunRecordBuilder().robots({1, 2}).threat(0.0, 0.0);
  b.state(false).robot(1, 0.0, 0.0).robot(2, 50.0, 50.0);
  b.state(false).robot(1, 3.0, 4.0).robot(2, 50.0, 50.0);
  b.state(false).robot(1, 3.0, 10.0).robot(2, 50.0, 50.0);
  const Summary s = compute_summary(b.build());
  EXPECT_DOUBLE_EQ(s.path_length_m.at(1), 11.0);
  EXPECT_DOUBLE_EQ(s.path_length_m.at(2), 0.0);
}

TEST(Energy, GivenConstantSpeedsUntilTheEscape_WhenSummarised_ThenEnergyIsPowerTimesTimeUpToTheEscapeTime) {
  RunRecordBuilder b = two_robots();
  for (const bool e : {false, false, false, true, true}) pair_state(b, e, 1.0);
  const Summary s = compute_summary(b.build());
  // default model P = 7.4 v + 0.29 [W]; 2 robots x 3 steps before t = 0.3 s x 0.1 s
  EXPECT_NEAR(s.energy_kj, 2 * 3 * (7.4 * 1.0 + 0.29) * 0.1 / 1000.0, 1e-15);
}

TEST(Energy, GivenACustomModelWithAccelerationTerms_WhenSummarised_ThenAccelerationIsTheSpeedChangeOverDt) {
  RunRecordBuilder b = RunRecordBuilder().robots({1}).threat(0.0, 0.0);
  b.state(false).robot(1, 50.0, 50.0, 0.5);  // from rest: a = 5
  b.state(false).robot(1, 50.0, 50.0, 0.7);  // a = 2
  EnergyModel m;
  m.c3 = 1.0;  // P = a^2
  EXPECT_NEAR(compute_summary(b.build(), m).energy_kj, (25.0 + 4.0) * 0.1 / 1000.0, 1e-15);
}

TEST(SummaryJson, GivenASummary_WhenWritten_ThenItHasTheKeysScriptsReadWithTheirValues) {
  RunRecordBuilder b = two_robots();
  for (const bool e : {false, true}) pair_state(b, e);
  Summary s = compute_summary(b.build());
  s.version = "9.9.9";
  const auto j = nlohmann::json::parse(to_json(s));
  for (const char* key : {"success", "escape_time_s", "energy_kj", "collisions", "lost_members", "min_separation_m",
                          "min_clearance_m", "path_length_m", "steps", "seed", "params_sha256", "version"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["success"], true);
  EXPECT_DOUBLE_EQ(j["escape_time_s"].get<double>(), 0.1);
  EXPECT_EQ(j["steps"], 2);
  EXPECT_EQ(j["seed"], 11);
  EXPECT_EQ(j["params_sha256"], "abc123");
  EXPECT_EQ(j["version"], "9.9.9");
  EXPECT_DOUBLE_EQ(j["path_length_m"]["2"].get<double>(), 0.0);
}

TEST(SummaryJson, GivenAnIncompleteRunOrNoEscape_WhenWritten_ThenSuccessIsFalseAndEscapeTimeNull) {
  RunRecordBuilder b = two_robots();
  pair_state(b, true);
  Summary s = compute_summary(b.build());
  s.complete = false;
  EXPECT_EQ(nlohmann::json::parse(to_json(s))["success"], false);
  RunRecordBuilder c = two_robots();
  pair_state(c, false);
  EXPECT_TRUE(nlohmann::json::parse(to_json(compute_summary(c.build())))["escape_time_s"].is_null());
}

}  // namespace
}  // namespace shoal::observer
