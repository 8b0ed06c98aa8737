// Kinematics of eq. (1)-(2), arena walls, moving obstacles, threats on
// schedule, contacts, and when a run ends.
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "scenario_builder.hpp"
#include "shoal/contract/threat_event.hpp"
#include "shoal/world/world.hpp"

namespace shoal::world {
namespace {

using test::command;
using test::ScenarioBuilder;

int count(const WorldState& s, EventKind kind) {
  int n = 0;
  for (const auto& e : s.events) n += e.kind == kind;
  return n;
}

/// Steps a world with one fixed command per robot (nullopt: none).
WorldState advance_all(World& w, const std::vector<std::optional<std::pair<double, double>>>& heading_speed) {
  std::vector<std::optional<Command>> cmds(w.robot_count());
  for (std::size_t i = 0; i < cmds.size() && i < heading_speed.size(); ++i) {
    if (heading_speed[i]) cmds[i] = command(w.robot_id(i), w.step(), heading_speed[i]->first, heading_speed[i]->second);
  }
  return w.advance(cmds);
}

TEST(WorldKinematics, GivenAHeadingAndSpeed_WhenAdvanced_ThenThePoseFollowsEq1And2) {
  World w(ScenarioBuilder().robot(1, 5.0, 5.0).build());
  const double theta = 0.6, v = 1.2, dt = 0.1;
  const WorldState s = advance_all(w, {{{theta, v}}});
  // the state reports the pose at the start of the step and the command applied
  EXPECT_EQ(s.step, 0);
  EXPECT_EQ(s.robots[0].x, 5.0);
  EXPECT_EQ(s.robots[0].heading, theta);
  const Pose p = w.sense(0).self;
  EXPECT_DOUBLE_EQ(p.x, 5.0 + v * dt * std::cos(theta));
  EXPECT_DOUBLE_EQ(p.y, 5.0 + v * dt * std::sin(theta));
  EXPECT_EQ(w.step(), 1);
  EXPECT_DOUBLE_EQ(w.time(), 0.1);
}

TEST(WorldKinematics, GivenARobotDrivingIntoTheWall_WhenAdvanced_ThenItStopsAtTheBoundaryWithOneContactEvent) {
  World w(ScenarioBuilder().arena(10.0, 10.0).robot(1, 9.5, 5.0).build());
  int contacts = 0;
  for (int k = 0; k < 20; ++k) contacts += count(advance_all(w, {{{0.0, 1.4}}}), EventKind::WallContact);
  EXPECT_DOUBLE_EQ(w.sense(0).self.x, 10.0 - 0.2);
  EXPECT_EQ(contacts, 1);  // the onset only
}

TEST(WorldKinematics, GivenAMovingObstacle_WhenAdvanced_ThenItMovesByItsVelocityAndBouncesAtTheWall) {
  World w(ScenarioBuilder().arena(10.0, 10.0).robot(1, 1.0, 1.0).obstacle(8.0, 5.0, 1.0, 1.0, 0.0, true).build());
  WorldState s = advance_all(w, {});
  ASSERT_EQ(s.moving_obstacles.size(), 1u);
  EXPECT_EQ(s.moving_obstacles[0].x, 8.0);  // position at the start of the step
  s = advance_all(w, {});
  EXPECT_DOUBLE_EQ(s.moving_obstacles[0].x, 8.1);
  double max_x = 0.0;
  for (int k = 0; k < 100; ++k) max_x = std::max(max_x, advance_all(w, {}).moving_obstacles[0].x);
  EXPECT_LT(max_x, 9.2);  // turned back at the wall
  EXPECT_LT(advance_all(w, {}).moving_obstacles[0].x, 8.0);
}

TEST(WorldKinematics, GivenAThreatScheduledAtTwoSeconds_WhenTimePasses_ThenItAppearsThenWithAnEventAndIsSensedOnlyAfter) {
  World w(ScenarioBuilder().robot(1, 5.0, 5.0).threat(7.0, 5.0, 2.0).build());
  int appeared_at = -1;
  for (int k = 0; k < 40; ++k) {
    const bool sensed_before = !w.sense(0).threats.empty();
    const WorldState s = advance_all(w, {});
    if (count(s, EventKind::ThreatAppeared) == 1) {
      EXPECT_EQ(appeared_at, -1) << "announced twice";
      appeared_at = k;
    }
    EXPECT_EQ(sensed_before, k >= 20) << "step " << k;
  }
  EXPECT_EQ(appeared_at, 20);  // t = 2.0 s at dt = 0.1
}

TEST(WorldKinematics, GivenTwoRobotsDrivingTogether_WhenTheyTouch_ThenOneRobotCollisionEventMarksTheOnset) {
  World w(ScenarioBuilder().robot(1, 5.0, 5.0).robot(2, 6.0, 5.0).build());
  int collisions = 0;
  for (int k = 0; k < 20; ++k) collisions += count(advance_all(w, {{{0.0, 0.5}}, {{M_PI, 0.5}}}), EventKind::RobotCollision);
  EXPECT_EQ(collisions, 1);
}

TEST(WorldKinematics, GivenARobotDrivingIntoAnObstacle_WhenItTouches_ThenOneObstacleCollisionEventIsRaised) {
  World w(ScenarioBuilder().robot(1, 5.0, 5.0).obstacle(7.0, 5.0, 1.0).build());
  int collisions = 0;
  for (int k = 0; k < 20; ++k) collisions += count(advance_all(w, {{{0.0, 1.0}}}), EventKind::ObstacleCollision);
  EXPECT_EQ(collisions, 1);
}

TEST(WorldKinematics, GivenRobotsThatNeverGetSafe_WhenTMaxPasses_ThenTheRunEndsByTMax) {
  World w(ScenarioBuilder().t_max(1.0).robot(1, 5.0, 5.0).threat(6.0, 5.0).build());
  int steps = 0;
  while (!w.finished() && steps < 1000) {
    advance_all(w, {});
    ++steps;
  }
  EXPECT_EQ(steps, 10);
  EXPECT_EQ(w.finish_reason(), "t_max");
}

TEST(WorldKinematics, GivenARobotBeyondTheDangerRadius_WhenEscapedLongEnough_ThenTheRunEndsEscaped) {
  World w(ScenarioBuilder().arena(60, 10).danger_radius(10.0).end_after_escape(1.0).robot(1, 5.0, 5.0).threat(1.0, 5.0).build());
  bool escaped_seen = false;
  int steps = 0;
  while (!w.finished() && steps < 1000) {
    const WorldState s = advance_all(w, {{{0.0, 1.4}}});
    escaped_seen = escaped_seen || s.escaped;
    ++steps;
  }
  EXPECT_TRUE(escaped_seen);
  EXPECT_EQ(w.finish_reason(), "escaped");
  // 6 m to go at 0.14 m per step: escaped from step 43 (t = 4.3 s), then 1 s more
  EXPECT_EQ(steps, 53);
}

TEST(WorldKinematics, GivenAScenario_WhenAskedForRunInfo_ThenItCopiesTheScenario) {
  const Scenario sc = ScenarioBuilder().robot(3, 1.0, 1.0).robot(7, 2.0, 2.0).threat(5.0, 5.0, 1.5).obstacle(9, 9, 1).build();
  const World w(sc);
  const RunInfo info = w.run_info();
  EXPECT_EQ(info.robot_ids, (std::vector<std::uint32_t>{3, 7}));
  EXPECT_EQ(info.threats.size(), 1u);
  EXPECT_EQ(info.threats[0].appear_at_s, 1.5);
  EXPECT_EQ(info.obstacles.size(), 1u);
  EXPECT_EQ(info.sensing_range, sc.sensing_range);
  EXPECT_EQ(info.max_speed, sc.max_speed);
  EXPECT_EQ(w.index_of(7), 1u);
  EXPECT_FALSE(w.index_of(5).has_value());
}

TEST(BesideSwarmThreat, GivenASwarmMovingEast_WhenTheThreatAppears_ThenItIsBesideTheSwarmsLeftEdge) {
  Scenario sc = ScenarioBuilder().arena(100, 100).robot(1, 20, 50).robot(2, 20, 52).robot(3, 22, 48).threat(2, 2, 0.0).build();
  sc.threats.push_back(ThreatInfo{50, 50, 1.0});
  sc.threat_placements = {std::nullopt, BesideSwarm{2.0, 5.0, 0.5}};
  World w(sc);
  WorldState s;
  for (int k = 0; k < 10; ++k) s = advance_all(w, {{{0.0, 1.0}}, {{0.0, 1.0}}, {{0.0, 1.0}}});
  // at t = 1 s the swarm's centroid is (21.67 + 1, 50); its left edge (north) is robot 2, 2 m north
  const auto& t = w.scenario().threats[1];
  EXPECT_NEAR(t.x, 20.0 + 2.0 / 3.0 + 1.0 + 2.0, 1e-9);
  EXPECT_NEAR(t.y, 50.0 + 2.0 + 5.0, 1e-9);
  // it is announced, with its position, in the step it appears
  s = advance_all(w, {{{0.0, 1.0}}, {{0.0, 1.0}}, {{0.0, 1.0}}});
  ASSERT_EQ(count(s, EventKind::ThreatAppeared), 1);
  EXPECT_EQ(s.events[0].detail, threat_appeared_detail(1, t.x, t.y));
  const auto parsed = threat_appeared_position(s.events[0].detail);
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->x, t.x);
  EXPECT_EQ(parsed->y, t.y);
  // and sensed by the robot on that flank
  bool sensed = false;
  for (const auto& th : w.sense(1).threats) sensed = sensed || (th.x == t.x && th.y == t.y);
  EXPECT_TRUE(sensed);
}

TEST(BesideSwarmThreat, GivenTheWallOnTheAskedSide_WhenTheThreatAppears_ThenItAppearsOnTheOtherSide) {
  Scenario sc = ScenarioBuilder().arena(100, 100).robot(1, 50, 95).robot(2, 52, 95).threat(2, 2, 0.0).build();
  sc.threats.push_back(ThreatInfo{50, 50, 0.5});
  sc.threat_placements = {std::nullopt, BesideSwarm{0.0, 6.0, 0.5}};  // left of an eastward course: north, past the wall
  World w(sc);
  for (int k = 0; k < 6; ++k) advance_all(w, {{{0.0, 1.0}}, {{0.0, 1.0}}});
  const auto& t = w.scenario().threats[1];
  EXPECT_NEAR(t.y, 95.0 - 6.0, 1e-9);
  EXPECT_GT(t.x, 50.0);
}

TEST(BesideSwarmThreat, GivenTheSameScenarioTwice_WhenRun_ThenTheThreatAppearsAtTheSamePoint) {
  Scenario sc = ScenarioBuilder().arena(60, 60).robot(1, 20, 30).robot(2, 22, 31).threat(2, 2, 0.0).build();
  sc.threats.push_back(ThreatInfo{30, 30, 0.3});
  sc.threat_placements = {std::nullopt, BesideSwarm{1.0, -3.0, 3.0}};
  World a(sc), b(sc);
  for (int k = 0; k < 5; ++k) {
    advance_all(a, {{{0.3, 0.8}}, {{0.2, 0.9}}});
    advance_all(b, {{{0.3, 0.8}}, {{0.2, 0.9}}});
  }
  EXPECT_EQ(a.scenario().threats[1].x, b.scenario().threats[1].x);
  EXPECT_EQ(a.scenario().threats[1].y, b.scenario().threats[1].y);
}

TEST(BesideSwarmThreat, GivenASwarmAtRest_WhenTheThreatAppears_ThenItsCourseIsAwayFromTheThreatAlreadyThere) {
  // the first threat is west of the swarm: "ahead" is east, and left is north
  Scenario sc = ScenarioBuilder().arena(100, 100).robot(1, 50, 50).robot(2, 50, 52).threat(40, 51, 0.0).build();
  sc.threats.push_back(ThreatInfo{50, 50, 0.5});
  sc.threat_placements = {std::nullopt, BesideSwarm{3.0, 4.0, 3.0}};
  World w(sc);
  for (int k = 0; k < 6; ++k) advance_all(w, {std::nullopt, std::nullopt});
  const auto& t = w.scenario().threats[1];
  EXPECT_NEAR(t.x, 53.0, 1e-9);
  EXPECT_NEAR(t.y, 51.0 + 1.0 + 4.0, 1e-9);
}

}  // namespace
}  // namespace shoal::world
