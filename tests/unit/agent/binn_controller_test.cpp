// The paper's controller end to end on hand-built sensor views: modes and the
// hand-off, hierarchy, the range limits of the repulsive forces (eq. 15, 16),
// the ratio and the speed over long random runs.
#include "shoal/agent/binn_controller.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sensor_view_builder.hpp"
#include "shoal/agent/hierarchy.hpp"

namespace shoal::agent {
namespace {

using test::SensorViewBuilder;

/// cos of the angle between a heading and the direction (dx, dy).
double alignment(double heading, double dx, double dy) {
  return (std::cos(heading) * dx + std::sin(heading) * dy) / std::hypot(dx, dy);
}

class BinnControllerTest : public ::testing::Test {
 protected:
  BinnController make(RatioRule rule = RatioRule::Neurodynamic) const { return BinnController(params_, rule); }
  AgentParams params_;  // the documented defaults
};

// ---------------------------------------------------------------------------
// Modes, hierarchy, and what the command carries.

TEST_F(BinnControllerTest, GivenAnAlignRobotAlone_WhenStepped_ThenItHoldsStillInAlignWithNoIndex) {
  auto c = make();
  const Command cmd = c.step(SensorViewBuilder().id(4).step(9).at(30.5, 30.5, 0.3).build());
  EXPECT_EQ(cmd.robot_id, 4u);
  EXPECT_EQ(cmd.step, 9);
  EXPECT_EQ(cmd.mode, Mode::Align);
  EXPECT_EQ(cmd.hierarchy, kNoHierarchy);
  EXPECT_EQ(cmd.speed, 0.0);
  EXPECT_EQ(cmd.heading, 0.3);  // keeps the pose's heading
  EXPECT_EQ(cmd.alpha_attraction, params_.adaptive.initial_alpha_A);
}

TEST_F(BinnControllerTest, GivenAnAlignRobot_WhenItSensesAThreat_ThenItEscapesWithIndexOneAwayFromTheThreat) {
  auto c = make();
  const Command cmd = c.step(SensorViewBuilder().at(20.5, 20.5).threat(17.5, 18.5).build());
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_EQ(cmd.hierarchy, 1);
  EXPECT_GT(cmd.speed, 0.0);
  EXPECT_GT(alignment(cmd.heading, 20.5 - 17.5, 20.5 - 18.5), 0.5);
  EXPECT_EQ(c.threat_memory().threats().size(), 1u);
  // the Escape robot steers by a map of the whole arena
  EXPECT_EQ(c.debug().width, 70);
  EXPECT_EQ(c.debug().height, 70);
}

TEST_F(BinnControllerTest, GivenAnAlignRobot_WhenItSeesAnEscapeNeighbour_ThenItFollowsWithIndexTwoTowardsIt) {
  auto c = make();
  const Command cmd = c.step(SensorViewBuilder().at(30.5, 30.5).robot(2, 30.5, 36.5, Mode::Escape, 1).build());
  EXPECT_EQ(cmd.mode, Mode::Follow);
  EXPECT_EQ(cmd.hierarchy, 2);
  EXPECT_GT(cmd.speed, 0.0);
  EXPECT_GT(alignment(cmd.heading, 0.0, 1.0), 0.6);
  // a Follow robot steers by its small local map
  EXPECT_EQ(c.debug().width, params_.binn.local_size);
}

TEST_F(BinnControllerTest, GivenAnAlignRobot_WhenItSeesOnlyFollowNeighbours_ThenItFollowsWithTheLowestIndexPlusOne) {
  auto c = make();
  const Command cmd = c.step(
      SensorViewBuilder().at(30.5, 30.5).robot(2, 35.5, 30.5, Mode::Follow, 4).robot(3, 25.5, 30.5, Mode::Follow, 3).build());
  EXPECT_EQ(cmd.mode, Mode::Follow);
  EXPECT_EQ(cmd.hierarchy, 4);
  // attracted to the lowest index only (robot 3, to the west)
  EXPECT_GT(alignment(cmd.heading, -1.0, 0.0), 0.6);
}

TEST_F(BinnControllerTest, GivenAFollowRobotSeeingTwoEscapeRobots_WhenStepped_ThenItFollowsTheClosest) {
  // east at 6 m vs south at 7 m, then the other way round
  for (const bool east_closer : {true, false}) {
    auto c = make();
    const double de = east_closer ? 6.0 : 7.0, ds = east_closer ? 7.0 : 6.0;
    const Command cmd = c.step(SensorViewBuilder()
                                   .at(30.5, 30.5)
                                   .robot(2, 30.5 + de, 30.5, Mode::Escape, 1)
                                   .robot(3, 30.5, 30.5 - ds, Mode::Escape, 1)
                                   .build());
    ASSERT_EQ(cmd.mode, Mode::Follow);
    if (east_closer) {
      EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.6);
    } else {
      EXPECT_GT(alignment(cmd.heading, 0.0, -1.0), 0.6);
    }
  }
}

// ---------------------------------------------------------------------------
// The hand-off: a Follow robot that detects a new threat becomes Escape, and
// the old Escape robot, seeing that switch while it senses no threat, follows.

class HandOff : public BinnControllerTest {
 protected:
  // the hand-off the robot sees happen; rules.newest_escape_leads, which also
  // hands over when it did not, has tests of its own (shoal_rules_test.cpp)
  HandOff() { params_.rules.newest_escape_leads = false; }
  /// Robot 1 escapes from a threat at step 0 and has left it behind by step 1,
  /// where it sees robot 2 in `first_mode`.
  BinnController escaped_robot(Mode first_mode) {
    BinnController c = make();
    EXPECT_EQ(c.step(SensorViewBuilder().step(0).at(20.5, 20.5).threat(17.5, 20.5).build()).mode, Mode::Escape);
    const std::int32_t h = first_mode == Mode::Follow ? 2 : (first_mode == Mode::Escape ? 1 : kNoHierarchy);
    EXPECT_EQ(c.step(SensorViewBuilder().step(1).at(29.5, 20.5).robot(2, 33.5, 20.5, first_mode, h).build()).mode,
              Mode::Escape);
    return c;
  }
  static SensorViewBuilder neighbour_escapes(std::int64_t k) {
    return SensorViewBuilder().step(k).at(29.5, 20.5).robot(2, 33.5, 20.5, Mode::Escape, 1);
  }
};

TEST_F(HandOff, GivenAnEscapeRobotThatSensesNoThreat_WhenANeighbourSwitchesFollowToEscape_ThenItBecomesFollowWithIndexTwo) {
  BinnController c = escaped_robot(Mode::Follow);
  const Command cmd = c.step(neighbour_escapes(2).build());
  EXPECT_EQ(cmd.mode, Mode::Follow);
  EXPECT_EQ(cmd.hierarchy, 2);
}

TEST_F(HandOff, GivenAnEscapeRobotThatStillSensesAThreat_WhenANeighbourSwitchesFollowToEscape_ThenItStaysEscape) {
  BinnController c = escaped_robot(Mode::Follow);
  const Command cmd = c.step(neighbour_escapes(2).threat(24.5, 20.5).build());
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_EQ(cmd.hierarchy, 1);
}

TEST_F(HandOff, GivenAnEscapeRobot_WhenANeighbourHasShownEscapeSinceItFirstSawIt_ThenItStaysEscape) {
  BinnController c = escaped_robot(Mode::Escape);
  EXPECT_EQ(c.step(neighbour_escapes(2).build()).mode, Mode::Escape);
  EXPECT_EQ(c.step(neighbour_escapes(3).build()).mode, Mode::Escape);
}

TEST_F(HandOff, GivenAnEscapeRobot_WhenANeighbourSwitchesAlignToEscape_ThenItStaysEscape) {
  // only a Follow -> Escape switch is the paper's hand-off
  BinnController c = escaped_robot(Mode::Align);
  EXPECT_EQ(c.step(neighbour_escapes(2).build()).mode, Mode::Escape);
}

TEST_F(HandOff, GivenAnEscapeRobot_WhenTheFollowNeighbourDisappearsAndReturnsInEscape_ThenItStaysEscape) {
  // the switch was not observed: one step out of sight in between
  BinnController c = escaped_robot(Mode::Follow);
  EXPECT_EQ(c.step(SensorViewBuilder().step(2).at(29.5, 20.5).build()).mode, Mode::Escape);
  EXPECT_EQ(c.step(neighbour_escapes(3).build()).mode, Mode::Escape);
}

TEST_F(HandOff, GivenARobotThatHandedOff_WhenItSensesTheOldThreatAgain_ThenItStaysFollowButANewThreatMakesItEscape) {
  BinnController c = escaped_robot(Mode::Follow);
  ASSERT_EQ(c.step(neighbour_escapes(2).build()).mode, Mode::Follow);
  EXPECT_EQ(c.step(neighbour_escapes(3).threat(17.5, 20.5).build()).mode, Mode::Follow);
  EXPECT_EQ(c.step(neighbour_escapes(4).threat(34.5, 25.5).build()).mode, Mode::Escape);
}

TEST_F(HandOff, GivenAFollowRobot_WhenAThreatThatWasAlreadyThereComesIntoRange_ThenItStaysFollow) {
  // only the first robot to detect a threat leads (Fig. 2): a threat that
  // enters the sensing disk because the robot moved did not appear
  BinnController c = make();
  ASSERT_EQ(c.step(SensorViewBuilder().step(0).at(20.5, 20.5).robot(9, 22.5, 20.5, Mode::Escape, 1).build()).mode,
            Mode::Follow);
  const Command cmd = c.step(SensorViewBuilder()
                                 .step(1)
                                 .at(20.0, 20.5)
                                 .robot(9, 22.5, 20.5, Mode::Escape, 1)
                                 .threat(12.3, 20.5)  // 8.2 m from where it was, 7.7 m from where it is
                                 .build());
  EXPECT_EQ(cmd.mode, Mode::Follow);
}

TEST_F(HandOff, GivenAFollowRobot_WhenAThreatAppearsInsideItsSensingRange_ThenItBecomesEscape) {
  BinnController c = make();
  ASSERT_EQ(c.step(SensorViewBuilder().step(0).at(20.5, 20.5).robot(9, 22.5, 20.5, Mode::Escape, 1).build()).mode,
            Mode::Follow);
  const Command cmd = c.step(
      SensorViewBuilder().step(1).at(21.0, 20.5).robot(9, 23.0, 20.5, Mode::Escape, 1).threat(16.0, 20.5).build());
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_EQ(cmd.hierarchy, 1);
}

// ---------------------------------------------------------------------------
// A follower that loses sight of everyone it follows (remember_target).

class LostFollower : public BinnControllerTest {
 protected:
  /// A Follow robot at (30.5, 30.5) that saw its Escape robot at (35.5, 30.5).
  BinnController following(bool remember) {
    params_.rules.remember_target = remember;
    BinnController c = make();
    EXPECT_EQ(c.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(9, 35.5, 30.5, Mode::Escape, 1).build()).mode,
              Mode::Follow);
    return c;
  }
};

TEST_F(LostFollower, GivenTheRobotItFollowedIsGone_WhenItRemembers_ThenItHeadsForWhereItLastSawIt) {
  BinnController c = following(true);
  const Command cmd = c.step(SensorViewBuilder().step(1).at(30.5, 30.5).build());
  EXPECT_EQ(cmd.mode, Mode::Follow);
  EXPECT_GT(cmd.speed, 0.0);
  EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.7);
}

TEST_F(LostFollower, GivenItReachedTheRememberedPlace_WhenNobodyIsThere_ThenItStops) {
  BinnController c = following(true);
  ASSERT_GT(c.step(SensorViewBuilder().step(1).at(32.0, 30.5).build()).speed, 0.0);
  EXPECT_EQ(c.step(SensorViewBuilder().step(2).at(35.2, 30.5).build()).speed, 0.0);
  EXPECT_EQ(c.step(SensorViewBuilder().step(3).at(35.2, 30.5).build()).speed, 0.0);  // the memory is spent
}

class GoOnWhenLost : public BinnControllerTest, public ::testing::WithParamInterface<bool> {};

TEST_P(GoOnWhenLost, GivenNobodyAtTheRememberedPlace_WhenTheRobotItFollowedWasMoving_ThenItGoesOnThatWayOnce) {
  params_.rules.go_on_when_lost = GetParam();
  BinnController c = make();
  // robot 9 (Escape) seen twice, moving north at 1 m/s, then gone
  ASSERT_EQ(c.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(9, 33.5, 30.5, Mode::Escape, 1).build()).mode,
            Mode::Follow);
  c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(9, 33.5, 30.6, Mode::Escape, 1).build());
  // at the place it last saw robot 9, nobody in sight
  const Command there = c.step(SensorViewBuilder().step(2).at(33.5, 30.6).build());
  if (GetParam()) {
    EXPECT_GT(there.speed, 0.0);
    EXPECT_GT(alignment(there.heading, 0.0, 1.0), 0.7);  // north, the way robot 9 was going
    // R_s = 8 m on, nobody either: now it is lost
    EXPECT_EQ(c.step(SensorViewBuilder().step(3).at(33.5, 38.6).build()).speed, 0.0);
    EXPECT_EQ(c.step(SensorViewBuilder().step(4).at(33.5, 38.6).build()).speed, 0.0);
  } else {
    EXPECT_EQ(there.speed, 0.0);
  }
}

TEST_F(LostFollower, GivenNobodyAtTheRememberedPlace_WhenTheRobotItFollowedStoodStill_ThenItIsLost) {
  BinnController c = make();
  ASSERT_EQ(c.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(9, 33.5, 30.5, Mode::Escape, 1).build()).mode,
            Mode::Follow);
  c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(9, 33.5, 30.5, Mode::Escape, 1).build());
  EXPECT_EQ(c.step(SensorViewBuilder().step(2).at(33.5, 30.5).build()).speed, 0.0);
}

INSTANTIATE_TEST_SUITE_P(OnAndOff, GoOnWhenLost, ::testing::Bool());

TEST_F(LostFollower, GivenTheRobotItFollowedIsGone_WhenMemoryIsOff_ThenItStandsStill) {
  BinnController c = following(false);
  EXPECT_EQ(c.step(SensorViewBuilder().step(1).at(30.5, 30.5).build()).speed, 0.0);
}

TEST_F(LostFollower, GivenTheRememberedPlaceIsBeyondItsLocalMap_WhenItSeesNobody_ThenItStillHeadsThatWay) {
  BinnController c = make();
  ASSERT_EQ(c.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(9, 38.0, 30.5, Mode::Escape, 1).build()).mode,
            Mode::Follow);
  // 9.5 m east of the remembered place: outside the 17 x 17 cell map
  const Command cmd = c.step(SensorViewBuilder().step(1).at(28.5, 30.5).build());
  EXPECT_GT(cmd.speed, 0.0);
  EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.7);
}

// ---------------------------------------------------------------------------
// A follower cut off from the robots it followed (search_when_cut_off).

class CutOffFollower : public BinnControllerTest {
 protected:
  /// A Follow robot at (30.5, 30.5) with index 3: it follows robot 9 (index
  /// 2) 6 m east and sees robot 6 (index 3, a peer) and robot 7 (index 4, one
  /// that follows it) to the west.
  BinnController following(bool search) {
    params_.rules.search_when_cut_off = search;
    BinnController c = make();
    const Command cmd = c.step(SensorViewBuilder()
                                   .step(0)
                                   .at(30.5, 30.5)
                                   .robot(9, 36.5, 30.5, Mode::Follow, 2)
                                   .robot(6, 26.5, 33.5, Mode::Follow, 3)
                                   .robot(7, 26.5, 28.5, Mode::Follow, 4)
                                   .build());
    EXPECT_EQ(cmd.hierarchy, 3);
    return c;
  }
};

TEST_F(CutOffFollower, GivenOnlyRobotsWithAHigherIndexInSight_WhenItSearches_ThenItKeepsItsIndexAndHeadsWhereItLastSawItsOwn) {
  BinnController c = following(true);
  const Command cmd =
      c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(7, 26.5, 28.5, Mode::Follow, 4).build());
  EXPECT_EQ(cmd.hierarchy, 3);
  EXPECT_GT(cmd.speed, 0.0);
  EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.7);
}

TEST_F(CutOffFollower, GivenOnlyRobotsWithAHigherIndexInSight_WhenSearchIsOff_ThenItCountsUpAndFollowsThem) {
  BinnController c = following(false);
  const Command cmd =
      c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(7, 26.5, 28.5, Mode::Follow, 4).build());
  EXPECT_EQ(cmd.hierarchy, 5);  // the paper's rule: lowest index seen plus one
  EXPECT_GT(alignment(cmd.heading, 26.5 - 30.5, 28.5 - 30.5), 0.7);
}

TEST_F(CutOffFollower, GivenAPeerOfItsIndexInSight_WhenItsLeaderIsGone_ThenItTakesThePeersIndexPlusOneAndSearches) {
  // The peer is no nearer the Escape robot than it is: the paper's rule gives
  // it the peer's index + 1, its memory gives the direction.
  BinnController c = following(true);
  const Command cmd =
      c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(6, 26.5, 33.5, Mode::Follow, 3).build());
  EXPECT_EQ(cmd.hierarchy, 4);
  EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.7);  // east, where robot 9 was, not west to the peer
}

TEST_F(CutOffFollower, GivenAPeerOfItsIndexInSight_WhenSearchIsOff_ThenItFollowsThePeer) {
  BinnController c = following(false);
  const Command cmd =
      c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(6, 26.5, 33.5, Mode::Follow, 3).build());
  EXPECT_EQ(cmd.hierarchy, 4);
  EXPECT_GT(alignment(cmd.heading, 26.5 - 30.5, 33.5 - 30.5), 0.7);
}

TEST_F(CutOffFollower, GivenItsLeadersIndexRoseAboveItsOwn_WhenItSearches_ThenItKeepsItsIndexUntilWithinRdOfThePlace) {
  // e.g. the robot it followed handed the escape over and now follows others:
  // no robot in sight is nearer the Escape robot than it is
  BinnController c = following(true);
  const auto view = [](int step, double x) {
    return SensorViewBuilder()
        .step(step)
        .at(x, 30.5)
        .robot(9, 36.5, 30.5, Mode::Follow, 5)
        .robot(7, x - 4.0, 28.5, Mode::Follow, 6)
        .build();
  };
  Command cmd = c.step(view(1, 30.5));
  EXPECT_EQ(cmd.hierarchy, 3);
  EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.7);  // towards where robot 9 had index 2
  cmd = c.step(view(2, 34.0));                       // 2.5 m from that place: the search is over
  EXPECT_EQ(cmd.hierarchy, 6);                       // the paper's rule again: 9's index + 1
}

TEST_F(CutOffFollower, GivenItSearches_WhenItSeesALowerIndexAgain_ThenItFollowsThatRobot) {
  BinnController c = following(true);
  ASSERT_EQ(c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(7, 26.5, 28.5, Mode::Follow, 4).build()).hierarchy,
            3);
  Command cmd;
  for (int step = 2; step < 6; ++step) {  // a few steps: the old landscape fades, eq. (6)
    cmd = c.step(SensorViewBuilder()
                     .step(step)
                     .at(30.5, 30.5)
                     .robot(7, 26.5, 28.5, Mode::Follow, 4)
                     .robot(5, 30.5, 36.5, Mode::Follow, 2)
                     .build());
  }
  EXPECT_EQ(cmd.hierarchy, 3);
  EXPECT_GT(alignment(cmd.heading, 0.0, 1.0), 0.7);  // towards robot 5, not the remembered place
}

TEST_F(CutOffFollower, GivenItSearches_WhenItComesWithinRdOfTheRememberedPlace_ThenItFollowsWhomItSeesAgain) {
  BinnController c = following(true);
  ASSERT_EQ(c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(7, 26.5, 28.5, Mode::Follow, 4).build()).hierarchy,
            3);
  // 2 m from where robot 9 was, robot 7 (index 4) 2 m behind: the search is over
  const Command cmd =
      c.step(SensorViewBuilder().step(2).at(34.5, 30.5).robot(7, 32.5, 30.5, Mode::Follow, 4).build());
  EXPECT_EQ(cmd.hierarchy, 5);
}

class CutOffFollowerPull : public CutOffFollower, public ::testing::WithParamInterface<bool> {};

TEST_P(CutOffFollowerPull, GivenItSearchesWithAFollowerWithinRd_WhenAlphaHasFallen_ThenOnlyTheFullPullKeepsItOnItsWay) {
  params_.rules.full_memory_pull = GetParam();
  BinnController c = following(true);
  Command cmd;
  // robot 7 (index 4) 2 m north, within R_d: Algorithm 1 lowers alpha_A by U
  // each step, from 0.5 to 0 in five
  for (int step = 1; step <= 8; ++step) {
    cmd = c.step(SensorViewBuilder().step(step).at(30.5, 30.5).robot(7, 30.5, 32.5, Mode::Follow, 4).build());
  }
  ASSERT_EQ(cmd.hierarchy, 3);  // it searches
  ASSERT_DOUBLE_EQ(cmd.alpha_attraction, 0.0);
  // the repulsion command is one of the 8 neurons around it, south or diagonal
  if (GetParam()) {
    EXPECT_GT(alignment(cmd.heading, 1.0, 0.0), 0.9);  // C_A east to the remembered place, plus C_R away from 7
  } else {
    EXPECT_GE(alignment(cmd.heading, 0.0, -1.0), 0.7);  // alpha_A * C_A = 0: pushed away by its follower only
    EXPECT_LT(alignment(cmd.heading, 1.0, 0.0), 0.75);
  }
}

INSTANTIATE_TEST_SUITE_P(FullPullOnAndOff, CutOffFollowerPull, ::testing::Bool());

// ---------------------------------------------------------------------------
// Range limits of the repulsive forces.

class FollowRepulsion : public BinnControllerTest {
 protected:
  /// A Follow robot (index 2) at (30.5, 30.5) whose Escape robot has gone out
  /// of sight, so it has no attraction target: its force is repulsion only.
  BinnController follow_robot_without_target() {
    params_.rules.remember_target = false;  // no memory of where the Escape robot was: repulsion only
    BinnController c = make();
    EXPECT_EQ(c.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(9, 30.5, 36.5, Mode::Escape, 1).build()).mode,
              Mode::Follow);
    return c;
  }
  Command with_neighbour_at(BinnController& c, double dx, double dy) {
    return c.step(SensorViewBuilder().step(1).at(30.5, 30.5).robot(2, 30.5 + dx, 30.5 + dy, Mode::Align).build());
  }
};

TEST_F(FollowRepulsion, GivenANeighbourBeyondRd_WhenStepped_ThenThereIsNoRepulsionAndTheRobotStops) {
  for (const double d : {3.0001, 3.5, 5.0, 7.9}) {
    BinnController c = follow_robot_without_target();
    const Command cmd = with_neighbour_at(c, d, 0.0);
    EXPECT_EQ(cmd.mode, Mode::Follow);
    EXPECT_EQ(cmd.speed, 0.0) << "neighbour at " << d;
  }
}

TEST_F(FollowRepulsion, GivenANeighbourWithinRd_WhenStepped_ThenTheRobotIsPushedAwayFromIt) {
  for (const double d : {1.0, 2.0, 3.0}) {  // eq. (15): 0 < D(k,l) <= R_d
    BinnController c = follow_robot_without_target();
    const Command cmd = with_neighbour_at(c, d, 0.0);
    EXPECT_GT(cmd.speed, 0.0) << "neighbour at " << d;
    EXPECT_GT(alignment(cmd.heading, -1.0, 0.0), 0.6) << "neighbour at " << d;
  }
}

TEST_F(FollowRepulsion, GivenANeighbourNearerThanRobotObstacleDistance_WhenItIsABody_ThenTheRobotIsStillPushedAwayFromIt) {
  params_.rules.repulsion_bodies = true;
  for (const double d : {0.8, 1.0, 1.4}) {  // -E instead of +E: its neighbour neurons are inhibited
    BinnController c = follow_robot_without_target();
    const Command cmd = with_neighbour_at(c, d, 0.0);
    EXPECT_GT(cmd.speed, 0.0) << "neighbour at " << d;
    EXPECT_GT(alignment(cmd.heading, -1.0, 0.0), 0.6) << "neighbour at " << d;
  }
}

TEST_F(FollowRepulsion, GivenACrowd_WhenTheNearestIsABodyOrASource_ThenOnlyAsASourceItSendsTheRobotAtAnotherNeighbour) {
  // one robot 1.1 m east, five 2-2.3 m away on the other sides (all within R_d)
  const auto crowd = SensorViewBuilder()
                         .step(1)
                         .at(30.5, 30.5)
                         .robot(2, 31.6, 30.5, Mode::Align)
                         .robot(3, 28.5, 30.5, Mode::Align)
                         .robot(4, 28.7, 32.3, Mode::Align)
                         .robot(5, 28.7, 28.7, Mode::Align)
                         .robot(6, 30.5, 32.6, Mode::Align)
                         .robot(7, 30.5, 28.4, Mode::Align)
                         .build();
  params_.rules.repulsion_bodies = false;  // eq. (13) as written: +E at every neighbour within R_d
  BinnController source = follow_robot_without_target();
  EXPECT_GT(alignment(source.step(crowd).heading, -1.0, 0.0), 0.9);  // straight at robot 3, 2 m west
  params_.rules.repulsion_bodies = true;
  BinnController body = follow_robot_without_target();
  EXPECT_LT(alignment(body.step(crowd).heading, -1.0, 0.0), 0.0);  // into the gap north-east
}

TEST_F(BinnControllerTest, GivenAnEscapeRobotBeyondTheSafeDistance_WhenStepped_ThenFRTIsZeroAndItStops) {
  params_.rules.escape_to_safe_ground = false;  // eq. (16)'s d_s gate (safe ground stops it by its own rule)
  params_.forces.safe_distance = 5.0;
  BinnController c = make();
  // step 0: the threat 3 m away, inside d_s
  const Command near = c.step(SensorViewBuilder().step(0).at(20.5, 20.5).threat(17.5, 20.5).build());
  ASSERT_EQ(near.mode, Mode::Escape);
  EXPECT_GT(near.speed, 0.0);
  EXPECT_GT(alignment(near.heading, 1.0, 0.0), 0.5);
  // step 1: 8 m from the remembered threat, beyond d_s: eq. (16) gives 0
  const Command far = c.step(SensorViewBuilder().step(1).at(25.5, 20.5).build());
  EXPECT_EQ(far.mode, Mode::Escape);
  EXPECT_EQ(far.speed, 0.0);
  // step 2: exactly d_s from the remembered threat (out of sight): F_RT acts again
  const Command edge = c.step(SensorViewBuilder().step(2).at(22.5, 20.5).build());
  EXPECT_GT(edge.speed, 0.0);
  EXPECT_GT(alignment(edge.heading, 1.0, 0.0), 0.5);
}

TEST_F(BinnControllerTest, GivenAnAlignRobotThatHolds_WhenANeighbourIsClose_ThenItStaysStill) {
  auto c = make();
  EXPECT_EQ(c.step(SensorViewBuilder().at(30.5, 30.5).robot(2, 31.5, 30.5).build()).speed, 0.0);
}

TEST_F(BinnControllerTest, GivenAnAlignRobotThatSeparates_WhenANeighbourIsWithinRd_ThenItMovesAwayButNotWhenBeyond) {
  params_.align = AlignBehaviour::Separate;
  auto c = make();
  const Command close = c.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(2, 32.5, 30.5).build());
  EXPECT_EQ(close.mode, Mode::Align);
  EXPECT_GT(close.speed, 0.0);
  EXPECT_GT(alignment(close.heading, -1.0, 0.0), 0.6);
  auto d = make();
  EXPECT_EQ(d.step(SensorViewBuilder().step(0).at(30.5, 30.5).robot(2, 34.5, 30.5).build()).speed, 0.0);
}

// ---------------------------------------------------------------------------
// Avr(i) of eq. (25).

TEST(AverageNeighbourDistance, GivenDistances_WhenAveragedOverTheKNearest_ThenOnlyThoseCount) {
  EXPECT_DOUBLE_EQ(average_neighbour_distance({5.0, 1.0, 3.0, 7.0}, 2), 2.0);
  EXPECT_DOUBLE_EQ(average_neighbour_distance({5.0, 1.0, 3.0, 7.0}, 0), 4.0);
  EXPECT_DOUBLE_EQ(average_neighbour_distance({5.0, 1.0}, 6), 3.0);
  EXPECT_EQ(average_neighbour_distance({}, 3), 0.0);
}

// ---------------------------------------------------------------------------
// Long random runs: the ratio stays a convex split and speed stays in [0, V_max).

class RandomRuns : public BinnControllerTest, public ::testing::WithParamInterface<RatioRule> {};

TEST_P(RandomRuns, GivenLongRandomSensorSequences_WhenStepped_ThenAlphaInZeroOneSpeedInZeroVmaxAndEverythingFinite) {
  const RatioRule rule = GetParam();
  int moving = 0, alpha_moves = 0, escapes = 0, follows = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    BinnController c = make(rule);
    double x = 10.0 + 50.0 * u(rng), y = 10.0 + 50.0 * u(rng), heading = 0.0;
    double last_alpha = c.alpha_attraction();
    for (std::int64_t k = 0; k < 1500; ++k) {
      SensorViewBuilder b;
      b.step(k).at(x, y, heading);
      const int n = static_cast<int>(u(rng) * 9);
      for (int j = 0; j < n; ++j) {
        const double r = 8.0 * std::sqrt(u(rng)), a = 2.0 * M_PI * u(rng);
        const double m = u(rng);
        const Mode mode = m < 0.15 ? Mode::Escape : (m < 0.7 ? Mode::Follow : Mode::Align);
        const std::int32_t h = mode == Mode::Escape ? 1 : (mode == Mode::Follow ? 2 + static_cast<int>(u(rng) * 5) : 0);
        b.robot(static_cast<std::uint32_t>(j + 2), x + r * std::cos(a), y + r * std::sin(a), mode, h);
      }
      if (u(rng) < 0.5) b.obstacle(x + 16.0 * (u(rng) - 0.5), y + 16.0 * (u(rng) - 0.5), 0.3 + 2.0 * u(rng));
      if (u(rng) < 0.01) b.threat(x + 10.0 * (u(rng) - 0.5), y + 10.0 * (u(rng) - 0.5));
      const Command cmd = c.step(b.build());

      ASSERT_TRUE(std::isfinite(cmd.heading)) << "seed " << seed << " step " << k;
      ASSERT_TRUE(std::isfinite(cmd.speed)) << "seed " << seed << " step " << k;
      ASSERT_GE(cmd.speed, 0.0);
      ASSERT_LT(cmd.speed, params_.max_speed);
      ASSERT_GE(cmd.alpha_attraction, 0.0);
      ASSERT_LE(cmd.alpha_attraction, 1.0);
      ASSERT_GE(1.0 - cmd.alpha_attraction, 0.0);  // alpha_R
      ASSERT_LE(1.0 - cmd.alpha_attraction, 1.0);
      ASSERT_EQ(cmd.alpha_attraction, c.debug().alpha_attraction);
      if (cmd.mode == Mode::Escape) {
        ASSERT_EQ(cmd.hierarchy, 1);
        ++escapes;
      }
      if (cmd.mode == Mode::Follow) {
        ASSERT_GE(cmd.hierarchy, 2);
        ASSERT_LE(cmd.hierarchy, kMaxHierarchy);
        ++follows;
      }
      if (cmd.speed > 0.0) ++moving;
      if (cmd.alpha_attraction != last_alpha) ++alpha_moves;
      last_alpha = cmd.alpha_attraction;
      // the robot goes where it said, staying inside the arena
      x = std::clamp(x + cmd.speed * 0.1 * std::cos(cmd.heading), 0.5, 69.5);
      y = std::clamp(y + cmd.speed * 0.1 * std::sin(cmd.heading), 0.5, 69.5);
      heading = cmd.heading;
    }
  }
  // the run exercised what it claims to
  EXPECT_GT(moving, 1000);
  EXPECT_GT(follows, 100);
  EXPECT_GT(escapes, 100);
  if (rule != RatioRule::Fixed) {
    EXPECT_GT(alpha_moves, 100);
  }
}

INSTANTIATE_TEST_SUITE_P(AllRatioRules, RandomRuns,
                         ::testing::Values(RatioRule::Neurodynamic, RatioRule::DistanceOnly, RatioRule::Fixed),
                         [](const ::testing::TestParamInfo<RatioRule>& info) {
                           switch (info.param) {
                             case RatioRule::Neurodynamic: return std::string("Neurodynamic");
                             case RatioRule::DistanceOnly: return std::string("DistanceOnly");
                             case RatioRule::Fixed: return std::string("Fixed");
                           }
                           return std::string("Unknown");
                         });

}  // namespace
}  // namespace shoal::agent
