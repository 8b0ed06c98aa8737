// The methods `paper` and `shoal`, and each of shoal's rules switched on and
// off alone: every switch changes what it says it changes.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "sensor_view_builder.hpp"
#include "shoal/agent/binn_controller.hpp"
#include "shoal/agent/command_neuron.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/agent/mode_machine.hpp"
#include "shoal/agent/mode_observer.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/agent/safe_ground.hpp"
#include "shoal/agent/speed_law.hpp"

namespace shoal::agent {
namespace {

using test::SensorViewBuilder;

const std::filesystem::path kParamsDir = std::filesystem::path(SHOAL_SOURCE_DIR) / "deploy/params";

// ---- the methods -------------------------------------------------------------

TEST(Methods, GivenTheNameProposed_WhenParsed_ThenItIsThePapersMethod) {
  EXPECT_EQ(method_from_string("proposed"), Method::Paper);
  EXPECT_EQ(method_from_string("paper"), Method::Paper);
  EXPECT_EQ(method_from_string("shoal"), Method::Shoal);
  EXPECT_EQ(to_string(Method::Paper), "paper");
  EXPECT_EQ(all_methods().size(), 6u);
}

TEST(Methods, GivenThePapersDefaults_WhenRead_ThenEveryRuleIsOffAndTheReadingsAreLiteral) {
  const AgentParams p = default_params(Method::Paper);
  for (const auto& s : kRuleSwitches) EXPECT_FALSE(p.rules.*s.member) << s.name;
  EXPECT_EQ(p.forces.robot_obstacle_distance, 0.0);
  EXPECT_EQ(p.adaptive.average_over, 0);
  EXPECT_EQ(p.binn.A, 15.0);  // the paper's own numbers stay
  EXPECT_TRUE(method_params_conflict(Method::Paper, p).empty());
}

TEST(Methods, GivenShoalsDefaults_WhenRunAsThePaper_ThenTheConflictNamesARule) {
  const std::string why = method_params_conflict(Method::Paper, AgentParams{});
  EXPECT_NE(why.find("rules."), std::string::npos) << why;
  EXPECT_TRUE(method_params_conflict(Method::Shoal, AgentParams{}).empty());
  EXPECT_THROW(load_method_params(Method::Paper, kParamsDir / "default.yaml"), ParamsError);
}

TEST(Methods, GivenPaperYaml_WhenLoadedOverShoalsDefaults_ThenItIsThePapersMethod) {
  EXPECT_EQ(to_canonical_yaml(load_params(kParamsDir / "paper.yaml")), to_canonical_yaml(paper_params()));
  EXPECT_EQ(to_canonical_yaml(load_method_params(Method::Paper, {})), to_canonical_yaml(paper_params()));
  EXPECT_NO_THROW(load_method_params(Method::Paper, kParamsDir / "paper.yaml"));
}

TEST(Methods, GivenAnOldTopLevelRuleKey_WhenParsed_ThenTheErrorPointsToTheRulesGroup) {
  try {
    parse_params("remember_target: false\n", "old.yaml");
    FAIL() << "accepted";
  } catch (const ParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("rules.remember_target"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("old.yaml:1"), std::string::npos) << e.what();
  }
}

TEST(Methods, GivenEveryRule_WhenSetInAFile_ThenItIsReadUnderRules) {
  for (const auto& s : kRuleSwitches) {
    const AgentParams p = parse_params(std::string("rules:\n  ") + s.name + ": false\n", "r.yaml");
    EXPECT_FALSE(p.rules.*s.member) << s.name;
  }
}

// ---- handoff_needs_no_threat ---------------------------------------------------

TEST(HandoffRule, GivenAnEscapeRobotSensingAThreatAndSeeingANewEscape_WhenTheRuleIsOff_ThenItHandsOver) {
  ModeInputs in;
  in.senses_threat = true;
  in.sees_new_escape = true;
  EXPECT_EQ(next_mode(Mode::Escape, in, true), Mode::Escape);
  EXPECT_EQ(next_mode(Mode::Escape, in, false), Mode::Follow);
  in.senses_threat = false;
  EXPECT_EQ(next_mode(Mode::Escape, in, true), Mode::Follow);
}

// ---- new_threat_in_range_only ---------------------------------------------------

TEST(NewThreatRule, GivenAFollowerWalkingUpToAThreatThatWasThere_WhenTheRuleIsOn_ThenItIsNoNewThreat) {
  for (const bool in_range_only : {true, false}) {
    ModeObserver obs(8.0, 1.0, in_range_only);
    obs.observe(SensorViewBuilder().step(0).at(10.0, 10.0).build());
    // the threat at (19, 10) was 9 m away (out of range); now the robot is 7 m from it
    const ModeInputs in = obs.observe(SensorViewBuilder().step(1).at(12.0, 10.0).threat(19.0, 10.0).build());
    EXPECT_TRUE(in.senses_threat);
    EXPECT_EQ(in.senses_new_threat, !in_range_only) << in_range_only;
  }
}

TEST(NewThreatRule, GivenAThreatAppearingWithinRange_WhenEitherReading_ThenItIsNew) {
  for (const bool in_range_only : {true, false}) {
    ModeObserver obs(8.0, 1.0, in_range_only);
    obs.observe(SensorViewBuilder().step(0).at(10.0, 10.0).build());
    EXPECT_TRUE(obs.observe(SensorViewBuilder().step(1).at(10.0, 10.0).threat(14.0, 10.0).build()).senses_new_threat);
  }
}

// ---- skip_obstacle_cells and inhibited_fallback -------------------------------------

ShuntingGrid walled_in_grid() {
  // every neighbour of the centre (1,1) is an obstacle, so every one is negative
  ShuntingGrid g(3, 3, ShuntingParams{});
  for (int ix = 0; ix < 3; ++ix)
    for (int iy = 0; iy < 3; ++iy)
      if (ix != 1 || iy != 1) g.set_input(ix, iy, -70.0);
  g.integrate(0.01, 50);
  return g;
}

TEST(CommandRules, GivenEveryNeighbourAnObstacle_WhenObstacleCellsAreSkipped_ThenThereIsNoCommandNeuron) {
  const ShuntingGrid g = walled_in_grid();
  EXPECT_FALSE(attraction_command(g, Cell{1, 1}, CommandRules{true, true}).has_value());
  EXPECT_TRUE(attraction_command(g, Cell{1, 1}, CommandRules{false, true}).has_value());
}

TEST(CommandRules, GivenEveryNeighbourNegative_WhenTheFallbackIsOff_ThenRepulsionHasNoCommandNeuron) {
  const ShuntingGrid g = walled_in_grid();
  EXPECT_FALSE(repulsion_command(g, Cell{1, 1}, std::nullopt, CommandRules{false, false}).has_value());
  EXPECT_TRUE(repulsion_command(g, Cell{1, 1}, std::nullopt, CommandRules{false, true}).has_value());
}

// ---- inhibition_without_bodies -------------------------------------------------------

TEST(InhibitionRule, GivenThreeNeighboursWithinTheBodyDistanceAndNoObstacle_WhenBodiesAreNotCounted_ThenAlphaFalls) {
  // Three neighbours 1.4 m away, inside R_d: Avr(i) < R_d, so Algorithm 1
  // should lower alpha_A. Counted as bodies on the attraction map they add
  // sum [x_l]- and drive it up instead.
  for (const bool without_bodies : {false, true}) {
    AgentParams p;
    p.rules.inhibition_without_bodies = without_bodies;
    BinnController c(p, RatioRule::Neurodynamic);
    double alpha = 0.5;
    for (int k = 0; k < 10; ++k) {
      const auto v = SensorViewBuilder()
                         .step(k)
                         .at(30.5, 30.5)
                         .robot(2, 31.9, 30.5, Mode::Escape, 1)
                         .robot(3, 30.5, 31.9, Mode::Follow, 2)
                         .robot(4, 29.1, 30.5, Mode::Follow, 2)
                         .build();
      alpha = c.step(v).alpha_attraction;
    }
    if (without_bodies) {
      EXPECT_LT(alpha, 0.5);
    } else {
      EXPECT_GT(alpha, 0.5);
    }
  }
}

// ---- escape_distance_grows -------------------------------------------------------------

TEST(EscapeDistanceRule, GivenAnEscapeRobotThatHasSeenItsSwarm_WhenTheRuleIsOn_ThenItsEscapeDistanceGrowsBeyondTheReferenceSize) {
  struct Case {
    bool grows;
    int others;     // robots it sees besides itself
    int reference;  // forces.escape_distance_swarm
    int beyond;     // robots of its swarm beyond the reference
  };
  for (const Case k : {Case{false, 19, 13, 0}, Case{true, 5, 1, 5}, Case{true, 5, 13, 0}, Case{true, 19, 13, 7}}) {
    AgentParams p;
    p.rules.escape_distance_grows = k.grows;
    p.forces.escape_distance_swarm = k.reference;
    BinnController c(p, RatioRule::Neurodynamic);
    auto b = SensorViewBuilder().step(0).at(35.5, 35.5).threat(30.0, 30.0);
    for (int i = 0; i < k.others; ++i) b.robot(static_cast<std::uint32_t>(i + 2), 32.5 + (i % 5) * 1.5, 37.5 + (i / 5) * 1.5);
    c.step(b.build());
    EXPECT_DOUBLE_EQ(c.escape_distance(), p.forces.safe_distance + k.beyond * p.forces.escape_distance_per_robot)
        << k.grows << " " << k.others << " " << k.reference;
  }
}

// ---- escape_to_safe_ground -------------------------------------------------------------

TEST(SafeGround, GivenACornerThreat_WhenComputed_ThenEverySafeCellIsFarFromTheThreatAndTheWalls) {
  const Arena arena{70.0, 70.0};
  const NeuralMap map = NeuralMap::covering(arena, ShuntingParams{});
  SafeGround sg;
  const std::vector<SensedThreat> threats{{15.0, 15.0}};
  sg.update(map, arena, threats, SafeGroundParams{35.0, 8.0, 0.9});
  ASSERT_FALSE(sg.cells().empty());
  EXPECT_DOUBLE_EQ(sg.distance(), 35.0);
  for (const Cell& c : sg.cells()) {
    const auto p = map.position(c);
    EXPECT_GE(std::hypot(p.x() - 15.0, p.y() - 15.0), 35.0);
    EXPECT_GE(std::min({p.x(), 70.0 - p.x(), p.y(), 70.0 - p.y()}), 8.0);
  }
  EXPECT_TRUE(sg.contains(60.0, 60.0));
  EXPECT_FALSE(sg.contains(66.0, 60.0));  // beside the wall
  EXPECT_FALSE(sg.contains(30.0, 30.0));  // too near the threat
}

TEST(SafeGround, GivenACentreThreatInASmallArena_WhenTheWantedDistanceIsOutOfReach_ThenItShrinksToWhatTheArenaGives) {
  const Arena arena{50.0, 50.0};
  const NeuralMap map = NeuralMap::covering(arena, ShuntingParams{});
  SafeGround sg;
  const std::vector<SensedThreat> threats{{25.0, 25.0}};
  sg.update(map, arena, threats, SafeGroundParams{35.0, 8.0, 0.9});
  // the farthest wall-clear cell centre is (8.5, 8.5) or alike: 16.5 sqrt(2) m
  EXPECT_NEAR(sg.distance(), 0.9 * 16.5 * std::sqrt(2.0), 1e-9);
  EXPECT_FALSE(sg.cells().empty());
}

TEST(SafeGround, GivenTheSameInputs_WhenUpdatedAgain_ThenItKeepsTheCellsAndAnyChangedInputRecomputesThem) {
  const Arena arena{70.0, 70.0};
  const NeuralMap map = NeuralMap::covering(arena, ShuntingParams{});
  const auto fresh = [&](const std::vector<SensedThreat>& t, SafeGroundParams q) {
    SafeGround sg;
    sg.update(map, arena, t, q);
    return sg.cells();
  };
  const std::vector<SensedThreat> one{{15.0, 15.0}};
  const std::vector<SensedThreat> two{{15.0, 15.0}, {55.0, 55.0}};
  const SafeGroundParams q{35.0, 8.0, 0.9};
  SafeGround sg;
  sg.update(map, arena, one, q);
  sg.update(map, arena, one, q);
  EXPECT_EQ(sg.cells(), fresh(one, q));
  sg.update(map, arena, two, q);  // a new danger
  EXPECT_EQ(sg.cells(), fresh(two, q));
  EXPECT_NE(sg.cells(), fresh(one, q));
  SafeGroundParams nearer = q;
  nearer.escape_distance = 20.0;  // a grown or shrunk escape distance
  sg.update(map, arena, two, nearer);
  EXPECT_EQ(sg.cells(), fresh(two, nearer));
  EXPECT_DOUBLE_EQ(sg.distance(), 20.0);
  const std::vector<SensedThreat> moved{{15.0, 15.0}, {55.0, 54.0}};
  sg.update(map, arena, moved, nearer);  // same count, one place moved
  EXPECT_EQ(sg.cells(), fresh(moved, nearer));
}

/// Runs one Escape robot alone from (x, y) with a threat at (tx, ty) in a
/// w x h arena, moving it by its own commands; @return where it ends.
Eigen::Vector2d run_escape(bool safe_ground, double w, double h, double x, double y, double tx, double ty,
                           int steps, bool* stopped = nullptr) {
  AgentParams p;
  p.rules.escape_to_safe_ground = safe_ground;
  BinnController c(p, RatioRule::Neurodynamic);
  double speed = 0.0;
  for (int k = 0; k < steps; ++k) {
    const auto cmd = c.step(SensorViewBuilder().step(k).arena(w, h).at(x, y).threat(tx, ty).build());
    x = std::clamp(x + cmd.speed * 0.1 * std::cos(cmd.heading), 0.0, w);
    y = std::clamp(y + cmd.speed * 0.1 * std::sin(cmd.heading), 0.0, h);
    speed = cmd.speed;
  }
  if (stopped != nullptr) *stopped = speed == 0.0;
  return {x, y};
}

TEST(SafeGroundRule, GivenAThreatBetweenTheRobotAndTheArenaCentre_WhenItEscapes_ThenItReachesSafeGroundAwayFromTheWall) {
  // threat at (35, 12), robot at (35, 6) between it and the south wall: greedy
  // descent from the threat runs into the wall; climbing to safe ground goes round.
  bool stopped = false;
  const Eigen::Vector2d end = run_escape(true, 70.0, 70.0, 35.0, 6.0, 35.0, 12.0, 1500, &stopped);
  EXPECT_TRUE(stopped);
  EXPECT_GE(std::hypot(end.x() - 35.0, end.y() - 12.0), 35.0 - 1e-9) << end.transpose();
  EXPECT_GE(std::min({end.x(), 70.0 - end.x(), end.y(), 70.0 - end.y()}), 8.0 - 1e-9) << end.transpose();
  const Eigen::Vector2d greedy = run_escape(false, 70.0, 70.0, 35.0, 6.0, 35.0, 12.0, 1500);
  EXPECT_LT(std::min({greedy.x(), 70.0 - greedy.x(), greedy.y(), 70.0 - greedy.y()}), 8.0) << greedy.transpose();
}

TEST(SafeGroundRule, GivenACornerThreat_WhenItEscapes_ThenItStopsOnSafeGround) {
  bool stopped = false;
  const Eigen::Vector2d end = run_escape(true, 70.0, 70.0, 20.0, 20.0, 15.0, 15.0, 1500, &stopped);
  EXPECT_TRUE(stopped);
  EXPECT_GE(std::hypot(end.x() - 15.0, end.y() - 15.0), 35.0 - 1e-9) << end.transpose();
}

}  // namespace
}  // namespace shoal::agent

namespace shoal::agent {
namespace {

// ---- newest_escape_leads ----------------------------------------------------------------

TEST(NewestEscapeLeads, GivenANeighbourSeenTurningEscapeAfterThisRobot_WhenAsked_ThenItIsNewer) {
  ModeObserver obs(8.0, 1.0, true);
  obs.observe(SensorViewBuilder().step(6).at(10.0, 10.0).robot(2, 12.0, 10.0, Mode::Follow, 2).build());
  obs.observe(SensorViewBuilder().step(7).at(10.0, 10.0).robot(2, 12.0, 10.0, Mode::Escape, 1).build());
  EXPECT_TRUE(obs.sees_newer_escape(5, 9));   // it turned at step 6, this robot at 5
  EXPECT_FALSE(obs.sees_newer_escape(6, 1));  // the same step: the lower id (1) keeps the lead
  EXPECT_TRUE(obs.sees_newer_escape(6, 9));   // the same step: id 2 < 9 leads
  EXPECT_FALSE(obs.sees_newer_escape(7, 9));  // it is older than a robot that turned at 7
}

TEST(NewestEscapeLeads, GivenAnEscapeRobotThatFirstSeesAnotherEscapeRobotLater_WhenTheRuleIsOn_ThenItHandsOver) {
  for (const bool rule : {false, true}) {
    AgentParams p;
    p.rules.newest_escape_leads = rule;
    BinnController c(p, RatioRule::Neurodynamic);
    EXPECT_EQ(c.step(SensorViewBuilder().id(3).step(0).at(20.5, 20.5).threat(15.0, 15.0).build()).mode, Mode::Escape);
    for (int k = 1; k < 20; ++k) c.step(SensorViewBuilder().id(3).step(k).at(20.5, 20.5).build());
    // robot 2 comes into range already escaping (from a threat robot 3 never sensed)
    const auto cmd = c.step(SensorViewBuilder().id(3).step(20).at(20.5, 20.5).robot(2, 25.5, 20.5, Mode::Escape, 1).build());
    EXPECT_EQ(cmd.mode, rule ? Mode::Follow : Mode::Escape) << rule;
  }
}

TEST(NewestEscapeLeads, GivenTheRobotItFollowedBeforeItTurnedEscape_WhenSeenAgain_ThenItKeepsTheLead) {
  AgentParams p;
  p.rules.newest_escape_leads = true;
  BinnController c(p, RatioRule::Neurodynamic);
  c.step(SensorViewBuilder().id(3).step(0).at(20.5, 20.5).robot(2, 22.5, 20.5, Mode::Escape, 1).build());
  // a new threat appears beside robot 3: it turns Escape while robot 2 still is
  const auto cmd = c.step(
      SensorViewBuilder().id(3).step(1).at(20.5, 20.5).robot(2, 22.5, 20.5, Mode::Escape, 1).threat(17.0, 20.5).build());
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_EQ(c.step(SensorViewBuilder().id(3).step(2).at(20.5, 20.5).robot(2, 22.5, 20.5, Mode::Escape, 1).build()).mode,
            Mode::Escape);
}

TEST(NewestEscapeLeads, GivenTwoFollowersTurningEscapeAtTheSameStep_WhenTheyThenSeeEachOther_ThenOnlyTheHigherIdHandsOver) {
  // each sees the other's Follow -> Escape switch (the paper's hand-off
  // signal): without the rule both hand over and the swarm has no leader
  for (const bool rule : {false, true}) {
    AgentParams p;
    p.rules.newest_escape_leads = rule;
    p.rules.handoff_needs_no_threat = true;
    for (const std::uint32_t id : {2u, 5u}) {
      const std::uint32_t other = id == 2 ? 5 : 2;
      BinnController c(p, RatioRule::Neurodynamic);
      c.step(SensorViewBuilder().id(id).step(0).at(20.5, 20.5).robot(9, 24.5, 20.5, Mode::Escape, 1).robot(other, 22.5, 22.5, Mode::Follow, 2).build());
      // a threat appears within range of both, then goes out of range of both
      EXPECT_EQ(c.step(SensorViewBuilder().id(id).step(1).at(20.5, 20.5).robot(other, 22.5, 22.5, Mode::Follow, 2).threat(13.0, 20.5).build()).mode,
                Mode::Escape);
      const auto cmd = c.step(SensorViewBuilder().id(id).step(2).at(20.5, 20.5).robot(other, 22.5, 22.5, Mode::Escape, 1).build());
      const bool hands_over = rule ? id == 5 : true;
      EXPECT_EQ(cmd.mode, hands_over ? Mode::Follow : Mode::Escape) << "rule " << rule << " id " << id;
    }
  }
}

TEST(NewestEscapeLeads, GivenALeaderAtRestThatFirstSeesAMovingEscapeRobot_WhenNeitherSawTheOtherTurn_ThenTheOneAtRestHandsOver) {
  const auto observer_with = [](std::uint32_t other, double x_then, double x_now) {
    ModeObserver obs(8.0, 1.0, true);
    obs.observe(SensorViewBuilder().step(50).at(10.0, 10.0).robot(other, x_then, 10.0, Mode::Escape, 1).build());
    obs.observe(SensorViewBuilder().step(51).at(10.0, 10.0).robot(other, x_now, 10.0, Mode::Escape, 1).build());
    return obs;
  };
  // first seen already in Escape at step 50, after this robot turned (at 20): who turned later is unknown
  const auto obs = observer_with(7, 16.0, 16.0);
  EXPECT_TRUE(obs.sees_newer_escape(20, 9));   // default: the lower id (7) leads
  EXPECT_FALSE(obs.sees_newer_escape(20, 3));
  EXPECT_TRUE(obs.sees_newer_escape(20, 3, [](std::uint32_t) { return true; }));  // the tie-break decides
  // a robot it saw in Escape before it turned itself is older, whatever the tie-break
  EXPECT_FALSE(obs.sees_newer_escape(55, 9, [](std::uint32_t) { return true; }));

  // in the controller: robot 1, at rest on safe ground, meets robot 7 still fleeing
  AgentParams p;
  BinnController c(p, RatioRule::Neurodynamic);
  EXPECT_EQ(c.step(SensorViewBuilder().id(1).step(0).at(40.5, 40.5).threat(36.0, 36.0).build()).mode, Mode::Escape);
  Pose at{40.5, 40.5, 0.0};
  Command cmd;
  for (int k = 1; k < 400; ++k) {
    cmd = c.step(SensorViewBuilder().id(1).step(k).at(at.x, at.y).build());
    at.x += 0.1 * cmd.speed * std::cos(cmd.heading);
    at.y += 0.1 * cmd.speed * std::sin(cmd.heading);
  }
  ASSERT_EQ(cmd.mode, Mode::Escape);
  ASSERT_LT(cmd.speed, 0.2) << "it has reached safe ground";
  c.step(SensorViewBuilder().id(1).step(400).at(at.x, at.y).robot(7, at.x + 6.0, at.y, Mode::Escape, 1).build());
  cmd = c.step(SensorViewBuilder().id(1).step(401).at(at.x, at.y).robot(7, at.x + 5.9, at.y + 0.1, Mode::Escape, 1).build());
  EXPECT_EQ(cmd.mode, Mode::Follow) << "at rest, it hands over to the moving robot 7 although its own id is lower";
}

// ---- flee_alarm_places --------------------------------------------------------------------

TEST(FleeAlarmPlaces, GivenANeighbourSeenTurningEscape_WhenObserved_ThenWhereItTurnedIsAnAlarmPlace) {
  ModeObserver obs(8.0, 1.0, true);
  obs.observe(SensorViewBuilder().step(3).at(10.0, 10.0).robot(2, 14.0, 10.0, Mode::Follow, 2).robot(4, 10.0, 15.0, Mode::Escape, 1).build());
  EXPECT_TRUE(obs.alarm_places().empty());  // robot 4 was already escaping: no switch seen
  obs.observe(SensorViewBuilder().step(4).at(10.0, 10.0).robot(2, 14.0, 10.5, Mode::Escape, 1).robot(4, 10.0, 15.0, Mode::Escape, 1).build());
  ASSERT_EQ(obs.alarm_places().size(), 1u);
  EXPECT_DOUBLE_EQ(obs.alarm_places()[0].x, 14.0);
  EXPECT_DOUBLE_EQ(obs.alarm_places()[0].y, 10.5);
  // the same robot turning again half a metre away is the same place
  obs.observe(SensorViewBuilder().step(5).at(10.0, 10.0).robot(2, 14.0, 11.0, Mode::Follow, 2).build());
  obs.observe(SensorViewBuilder().step(6).at(10.0, 10.0).robot(2, 14.2, 11.0, Mode::Escape, 1).build());
  EXPECT_EQ(obs.alarm_places().size(), 1u);
}

TEST(FleeAlarmPlaces, GivenAFollowerThatSawAnAlarmAndLaterTurnsEscape_WhenTheRuleIsOn_ThenTheAlarmPlaceIsNoSafeGround) {
  for (const bool rule : {false, true}) {
    AgentParams p;
    p.rules.escape_to_safe_ground = true;
    p.rules.flee_flight_origin = false;
    p.rules.flee_alarm_places = rule;
    BinnController c(p, RatioRule::Neurodynamic);
    // following robot 2; robot 3 beside it turns Escape at (60.5, 45.5) on a threat it never senses
    c.step(SensorViewBuilder().step(0).at(60.5, 40.5).robot(2, 62.5, 40.5, Mode::Escape, 1).robot(3, 60.5, 45.5, Mode::Follow, 2).build());
    c.step(SensorViewBuilder().step(1).at(60.5, 40.5).robot(2, 62.5, 40.5, Mode::Escape, 1).robot(3, 60.5, 45.5, Mode::Escape, 1).build());
    // later, far from there, a threat appears beside it
    c.step(SensorViewBuilder().step(2).at(24.5, 40.5).build());
    EXPECT_EQ(c.step(SensorViewBuilder().step(3).at(24.5, 40.5).threat(20.0, 40.5).build()).mode, Mode::Escape);
    EXPECT_EQ(c.safe_ground().contains(60.0, 48.0), !rule) << rule;
    EXPECT_TRUE(c.safe_ground().contains(60.0, 10.0)) << rule;  // 35 m from both
  }
}

// ---- escape_towards_leader ------------------------------------------------------------------

TEST(EscapeTowardsLeader, GivenAFollowerWhoseLeadersWereEast_WhenItTurnsEscape_ThenOnlySafeGroundEastIsItsTarget) {
  // a threat in the middle of the west wall: safe ground lies both north-east
  // and south-east of the robot; its leaders were north-east
  for (const bool rule : {false, true}) {
    AgentParams p;
    p.rules.escape_to_safe_ground = true;
    p.rules.flee_flight_origin = false;
    p.rules.escape_towards_leader = rule;
    BinnController c(p, RatioRule::Neurodynamic);
    c.step(SensorViewBuilder().step(0).at(20.5, 35.5).robot(2, 24.5, 39.5, Mode::Escape, 1).build());
    EXPECT_EQ(c.step(SensorViewBuilder().step(1).at(20.5, 35.5).threat(14.0, 35.5).build()).mode, Mode::Escape);
    // both sides are safe ground; the rule only changes which is the target
    EXPECT_TRUE(c.safe_ground().contains(55.0, 60.0));
    EXPECT_TRUE(c.safe_ground().contains(55.0, 11.0));
    Pose at{20.5, 35.5, 0.0};
    for (int k = 2; k < 60; ++k) {
      const auto cmd = c.step(SensorViewBuilder().step(k).at(at.x, at.y).threat(14.0, 35.5).build());
      at.x += 0.1 * cmd.speed * std::cos(cmd.heading);
      at.y += 0.1 * cmd.speed * std::sin(cmd.heading);
    }
    if (rule) {
      EXPECT_GT(at.y, 35.5 + 0.5 * (at.x - 20.5)) << "north-east, towards its leaders: " << at.x << ", " << at.y;
    } else {
      EXPECT_LT(at.y, 35.5) << "without the rule, the nearer safe ground (south-east here): " << at.x << ", " << at.y;
    }
    EXPECT_GT(at.x, 20.5) << rule;
  }
}

// ---- flee_flight_origin -------------------------------------------------------------------

TEST(FleeFlightOrigin, GivenAFollowerThatTurnsEscapeOnANewThreat_WhenTheRuleIsOn_ThenWhereItJoinedIsNoSafeGround) {
  for (const bool rule : {false, true}) {
    AgentParams p;
    p.rules.escape_to_safe_ground = true;
    p.rules.flee_flight_origin = rule;
    BinnController c(p, RatioRule::Neurodynamic);
    // it joins the escape at (60.5, 40.5), following robot 2
    EXPECT_EQ(c.step(SensorViewBuilder().step(0).at(60.5, 40.5).robot(2, 62.5, 40.5, Mode::Escape, 1).build()).mode,
              Mode::Follow);
    // later, far from there, a threat appears beside it
    c.step(SensorViewBuilder().step(1).at(24.5, 40.5).build());
    EXPECT_EQ(c.step(SensorViewBuilder().step(2).at(24.5, 40.5).threat(20.0, 40.5).build()).mode, Mode::Escape);
    EXPECT_EQ(c.safe_ground().contains(60.0, 45.0), !rule) << rule;
  }
}

// ---- escape_keeps_distance ------------------------------------------------------------------

TEST(EscapeKeepsDistance, GivenAnEscapeRobotOnSafeGroundWithAnotherTooClose_WhenTheRuleIsOn_ThenItMovesAwayFromIt) {
  for (const bool rule : {false, true}) {
    AgentParams p;
    p.rules.escape_to_safe_ground = true;
    p.rules.escape_keeps_distance = rule;
    BinnController c(p, RatioRule::Neurodynamic);
    c.step(SensorViewBuilder().step(0).at(15.5, 15.5).threat(12.0, 12.0).build());
    Command cmd;
    for (int k = 1; k < 5; ++k) {
      cmd = c.step(SensorViewBuilder().step(k).at(55.5, 55.5).robot(2, 57.5, 55.5, Mode::Escape, 1).build());
    }
    if (rule) {
      EXPECT_GT(cmd.speed, 0.0);
      EXPECT_LT(std::cos(cmd.heading), 0.0) << cmd.heading;  // away from the Escape robot east of it
    } else {
      EXPECT_EQ(cmd.speed, 0.0);  // on safe ground F_RT is zero
    }
  }
}

}  // namespace
}  // namespace shoal::agent
