// Behaviour of the Berlinger (Blueswarm fountain + Lennard-Jones) baseline.
#include "shoal/agent/berlinger_controller.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "shoal/agent/params_io.hpp"
#include "sensor_view_builder.hpp"

namespace shoal::agent {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kVmax = 1.4;
constexpr double kRd = 3.0;
constexpr double kSafe = 40.0;

double deg(double d) { return d * kPi / 180.0; }
double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// Builds one robot's SensorView step by step.
class ViewBuilder {
 public:
  ViewBuilder() {
    v_.robot_id = 0;
    v_.dt_s = 0.5;
    v_.arena = {70.0, 70.0};
  }
  ViewBuilder& at(double x, double y, double heading) {
    v_.self = {x, y, heading};
    return *this;
  }
  ViewBuilder& time(double t, std::int64_t step) {
    v_.time_s = t;
    v_.step = step;
    return *this;
  }
  ViewBuilder& dt(double dt) {
    v_.dt_s = dt;
    return *this;
  }
  ViewBuilder& threat(double x, double y) {
    v_.threats.push_back({x, y});
    return *this;
  }
  ViewBuilder& robot(std::uint32_t id, double x, double y, Mode m = Mode::Align, std::int32_t h = kNoHierarchy) {
    v_.robots.push_back({id, x, y, m, h});
    return *this;
  }
  ViewBuilder& obstacle(double x, double y, double r) {
    test::add_sensed_circle(v_, x, y, r);
    return *this;
  }
  SensorView build() const { return v_; }

 private:
  SensorView v_;
};

BerlingerController make(BerlingerParams p = {}) { return BerlingerController(p, kVmax, kRd, kSafe); }

/// fountain.py as written: an unseen predator stops the escape.
BerlingerParams literal_fountain() {
  BerlingerParams p;
  p.escape_until_safe_distance = false;
  return p;
}

TEST(BerlingerController, GivenThreatOnTheLeft_WhenStepped_ThenEscapesAt110DegreesFromTheThreatBearing) {
  // given: a robot at rest facing +x, a threat 5 m to its left (bearing +90 deg)
  auto c = make();
  const SensorView view = ViewBuilder().at(10, 10, 0.0).threat(10, 15).build();
  // when
  const Command cmd = c.step(view);
  // then: heading = bearing + 110 deg (threat on the left -> +110), mode Escape, index 1
  EXPECT_NEAR(wrap(cmd.heading - deg(90.0)), deg(110.0), 1e-12);
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_EQ(cmd.hierarchy, 1);
  EXPECT_EQ(c.state(), BerlingerController::State::PredatorEscape);
}

TEST(BerlingerController, GivenThreatOnTheRight_WhenStepped_ThenEscapesAtMinus110Degrees) {
  auto c = make();
  const SensorView view = ViewBuilder().at(10, 10, 0.0).threat(10, 5).build();  // bearing -90 deg
  const Command cmd = c.step(view);
  EXPECT_NEAR(wrap(cmd.heading - deg(-90.0)), deg(-110.0), 1e-12);
}

TEST(BerlingerController, GivenASharpTurn_WhenEscaping_ThenSpeedFollowsTheFountainLawAndRecoversOnceTurned) {
  // given: threat on the left; the escape heading is 160 deg away from the current one
  auto c = make();
  // when: first step (turn of -160 deg)
  const Command first = c.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).time(0.0, 0).build());
  // then: v = Vmax * min(1, 2 - 2|phi|/pi) with |phi| = 160 deg
  EXPECT_NEAR(first.speed, kVmax * (2.0 - 2.0 * deg(160.0) / kPi), 1e-12);
  // when: next step, facing the escape heading (the robot turns without delay)
  const Command second = c.step(ViewBuilder().at(10, 10, first.heading).threat(10, 15).time(0.5, 1).build());
  // then: full speed, and the threat still sits 110 deg off the heading
  EXPECT_NEAR(second.speed, kVmax, 1e-12);
  EXPECT_NEAR(std::abs(wrap(second.heading - deg(90.0))), deg(110.0), 1e-12);
}

TEST(BerlingerController, GivenTheThreatBehindGateOn_WhenTheThreatIsAhead_ThenItDoesNotEscape) {
  BerlingerParams p;
  p.require_threat_behind = true;
  auto ahead = make(p);
  const Command a = ahead.step(ViewBuilder().at(10, 10, 0.0).threat(15, 10).build());
  EXPECT_EQ(a.mode, Mode::Align);
  EXPECT_DOUBLE_EQ(a.speed, 0.0);
  auto behind = make(p);
  const Command b = behind.step(ViewBuilder().at(10, 10, 0.0).threat(5, 11).build());
  EXPECT_EQ(b.mode, Mode::Escape);
  EXPECT_GT(b.speed, 0.0);
}

TEST(BerlingerController, GivenNoThreatAndNoEscapingNeighbour_WhenStepped_ThenStaysAtRestInAlign) {
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10, 0.3).robot(1, 12, 10).robot(2, 10, 13).build());
  EXPECT_EQ(cmd.mode, Mode::Align);
  EXPECT_DOUBLE_EQ(cmd.speed, 0.0);
  EXPECT_EQ(cmd.hierarchy, kNoHierarchy);
}

TEST(BerlingerController, GivenANeighbourInEscape_WhenItIsFartherThanRd_ThenTheRobotIsAttractedTowardIt) {
  // given: a recruited robot; the neighbour 5 m away along +y (beyond R_d = 3)
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10, deg(90.0)).robot(1, 10, 15, Mode::Escape, 1).build());
  // then: LJ attraction -> heading toward the neighbour, moving, shown as Follow with index 2
  EXPECT_EQ(cmd.mode, Mode::Follow);
  EXPECT_EQ(cmd.hierarchy, 2);
  EXPECT_NEAR(wrap(cmd.heading - deg(90.0)), 0.0, 1e-9);
  EXPECT_GT(cmd.speed, 0.0);
  EXPECT_LE(cmd.speed, kVmax);
}

TEST(BerlingerController, GivenANeighbourCloserThanRd_WhenAggregating_ThenTheRobotIsRepelled) {
  // given: recruited, facing away from a neighbour 1 m behind it
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10, 0.0).robot(1, 9, 10, Mode::Follow, 2).build());
  // then: LJ repulsion points +x (away); strongly repelled -> caudal at its cap -> V_max
  EXPECT_NEAR(wrap(cmd.heading), 0.0, 1e-9);
  EXPECT_NEAR(cmd.speed, kVmax, 1e-12);
}

TEST(BerlingerController, GivenTheTargetOutsideTheCaudalRange_WhenAggregating_ThenItTurnsOnTheSpot) {
  // given: facing +x, attracted toward a neighbour straight behind (turn of 180 deg)
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10, 0.0).robot(1, 4, 10, Mode::Escape, 1).build());
  EXPECT_NEAR(std::abs(wrap(cmd.heading)), kPi, 1e-9);
  EXPECT_DOUBLE_EQ(cmd.speed, 0.0);
}

TEST(BerlingerController, GivenTheThreatLost_WhenUnseenFor2s_ThenItStopsMeanwhileAndThenAggregatesAndTurns) {
  auto c = make(literal_fountain());
  double h = c.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).time(0.0, 0).build()).heading;
  // when: the threat is out of view for 3 iterations of 0.5 s
  for (int k = 1; k <= 3; ++k) {
    const Command cmd = c.step(ViewBuilder().at(10, 10, h).time(0.5 * k, k).build());
    EXPECT_DOUBLE_EQ(cmd.speed, 0.0) << "fountain.py waits for the predator, iteration " << k;
    EXPECT_EQ(cmd.mode, Mode::Escape);
    h = cmd.heading;
  }
  EXPECT_EQ(c.state(), BerlingerController::State::PredatorEscape);
  // when: the fourth unseen iteration (2.0 s)
  const Command fourth = c.step(ViewBuilder().at(10, 10, h).robot(1, 18, 10).time(2.0, 4).build());
  // then: aggregate_and_turn acts in the same iteration, shown as Follow
  EXPECT_EQ(fourth.mode, Mode::Follow);
  EXPECT_EQ(c.state(), BerlingerController::State::AggregateAndTurn);
}

TEST(BerlingerController, GivenTheThreatOutOfView_WhenEscapingUntilSafeDistance_ThenItKeepsTheAngleToTheRememberedThreat) {
  // given: escape started from a threat on the left at (10, 15)
  auto c = make();
  c.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).time(0.0, 0).build());
  // when: far from it (20 m < d_s) and no longer sensing it
  const Command cmd = c.step(ViewBuilder().at(30, 10, 0.0).time(0.5, 1).build());
  // then: still Escape, 110 deg off the remembered bearing, moving
  const double bearing = std::atan2(15.0 - 10.0, 10.0 - 30.0);
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_NEAR(wrap(cmd.heading - bearing), deg(110.0), 1e-12);
  EXPECT_GT(cmd.speed, 0.0);
  // when: d_s away from it
  const Command done = c.step(ViewBuilder().at(10, 10 - kSafe, 0.0).time(1.0, 2).build());
  // then: the escape is over; aggregate_and_turn acts at once
  EXPECT_EQ(done.mode, Mode::Follow);
  EXPECT_EQ(c.state(), BerlingerController::State::Idle);  // no neighbours: centroid distance 0 < rejoin
}

TEST(BerlingerController, GivenAggregateAndTurn_WhenIterated_ThenHeadingSettles55DegreesOffTheCentroid) {
  // given: escaped from a threat on the left (s = +1), then lost it
  auto c = make(literal_fountain());
  double h = c.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).time(0.0, 0).build()).heading;
  for (int k = 1; k <= 4; ++k) h = c.step(ViewBuilder().at(10, 10, h).robot(1, 16, 10).time(0.5 * k, k).build()).heading;
  ASSERT_EQ(c.state(), BerlingerController::State::AggregateAndTurn);
  // when: a neighbour stays 6 m away along +x (beyond the 2.34 m rejoin distance)
  Command cmd;
  for (int k = 5; k < 60; ++k) {
    cmd = c.step(ViewBuilder().at(10, 10, h).robot(1, 16, 10).time(0.5 * k, k).build());
    h = cmd.heading;
  }
  // then: phi = 0.5 phi_c - 0.5*55 deg has its fixed point at phi_c = +55 deg,
  // i.e. heading = centroid bearing (0) - 55 deg; speed = Vmax (1 - 55/180)
  EXPECT_NEAR(wrap(cmd.heading), deg(-55.0), 1e-6);
  EXPECT_NEAR(cmd.speed, kVmax * (1.0 - 55.0 / 180.0), 1e-6);
}

TEST(BerlingerController, GivenAnEscapedThreat_WhenSeenAgain_ThenNoSecondEscapeButANewThreatTriggersOne) {
  auto c = make(literal_fountain());
  double h = c.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).time(0.0, 0).build()).heading;
  for (int k = 1; k <= 4; ++k) h = c.step(ViewBuilder().at(10, 10, h).time(0.5 * k, k).build()).heading;
  // a neighbour within the rejoin distance ends aggregate_and_turn -> Idle
  c.step(ViewBuilder().at(10, 10, h).robot(1, 11, 10).time(2.5, 5).build());
  ASSERT_EQ(c.state(), BerlingerController::State::Idle);
  // when: the same threat is in view again
  const Command again = c.step(ViewBuilder().at(10, 10, h).robot(1, 11, 10).threat(10, 15).time(3.0, 6).build());
  // then: no new escape (fountain.py's `escaped` flag)
  EXPECT_NE(again.mode, Mode::Escape);
  // when: a different threat appears
  const Command fresh = c.step(ViewBuilder().at(10, 10, h).robot(1, 11, 10).threat(10, 15).threat(4, 10).time(3.5, 7).build());
  EXPECT_EQ(fresh.mode, Mode::Escape);
}

TEST(BerlingerController, GivenAnEscapeNearNeighbours_WhenLongerThan30s_ThenItRegroups) {
  auto c = make();
  double h = 0.0;
  Command cmd;
  // given: threat always in view, a neighbour 4 m away (inside the 5.86 m regroup distance)
  for (int k = 0; k <= 60; ++k) {
    cmd = c.step(ViewBuilder().at(10, 10, h).threat(10, 15).robot(1, 14, 10).time(0.5 * k, k).build());
    h = cmd.heading;
    if (k < 60) {
      ASSERT_EQ(c.state(), BerlingerController::State::PredatorEscape) << "iteration " << k;
    }
  }
  // then: the 61st iteration (30.5 s > 30 s) hands over to aggregate_and_turn
  EXPECT_EQ(c.state(), BerlingerController::State::AggregateAndTurn);
}

TEST(BerlingerController, GivenAnObstacleAhead_WhenEscaping_ThenItIsIgnored) {
  // The original has no obstacle avoidance: the command must not depend on obstacles.
  auto with = make();
  auto without = make();
  const Command a = with.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).obstacle(8, 8, 1.5).build());
  const Command b = without.step(ViewBuilder().at(10, 10, 0.0).threat(10, 15).build());
  EXPECT_DOUBLE_EQ(a.heading, b.heading);
  EXPECT_DOUBLE_EQ(a.speed, b.speed);
}

TEST(BerlingerController, GivenNonFiniteInputs_WhenStepped_ThenTheCommandIsFiniteAndBounded) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto c = make();
  const SensorView views[] = {
      ViewBuilder().at(nan, 10, 0.0).threat(10, 15).build(),
      ViewBuilder().at(10, 10, inf).robot(1, 11, 10, Mode::Escape, 1).build(),
      ViewBuilder().at(10, 10, 0.0).threat(nan, 15).robot(2, inf, 3, Mode::Follow, 2).build(),
      ViewBuilder().at(10, 10, 0.0).dt(0.0).threat(10, 10).robot(3, 10, 10, Mode::Escape, 1).build(),
      ViewBuilder().at(10, 10, 0.0).dt(nan).robot(4, 10.0000001, 10, Mode::Escape, 1).build(),
  };
  for (const auto& v : views) {
    const Command cmd = c.step(v);
    EXPECT_TRUE(std::isfinite(cmd.heading));
    EXPECT_TRUE(std::isfinite(cmd.speed));
    EXPECT_GE(cmd.speed, 0.0);
    EXPECT_LE(cmd.speed, kVmax);
  }
}

TEST(BerlingerController, GivenBadParameters_WhenConstructed_ThenItFailsNamingTheField) {
  BerlingerParams p;
  p.lj_b = 12.0;  // a must exceed b
  try {
    BerlingerController c(p, kVmax, kRd, kSafe);
    FAIL() << "no exception";
  } catch (const ParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("berlinger.lj_a"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BerlingerController(BerlingerParams{}, 0.0, kRd, kSafe), ParamsError);
  EXPECT_THROW(BerlingerController(BerlingerParams{}, kVmax, kRd, 0.0), ParamsError);
}

}  // namespace
}  // namespace shoal::agent
