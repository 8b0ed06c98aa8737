// Behaviour of the Novák (modified Boids + escape term) baseline.
#include "shoal/agent/novak_controller.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "shoal/agent/params_io.hpp"
#include "sensor_view_builder.hpp"

namespace shoal::agent {
namespace {

constexpr double kVmax = 1.4;
constexpr double kRd = 3.0;
constexpr double kDt = 0.1;

class ViewBuilder {
 public:
  ViewBuilder() {
    v_.robot_id = 0;
    v_.dt_s = kDt;
    v_.arena = {70.0, 70.0};
  }
  ViewBuilder& at(double x, double y, double heading = 0.0) {
    v_.self = {x, y, heading};
    return *this;
  }
  ViewBuilder& time(double t) {
    v_.time_s = t;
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

NovakController make(NovakParams p = {}) { return NovakController(p, kVmax, kRd); }

TEST(NovakController, GivenANeighbourInsideRd_WhenStepped_ThenSeparationPushesAway) {
  auto c = make();
  c.step(ViewBuilder().at(10, 10).robot(1, 10 + 0.9 * kRd, 10).build());
  EXPECT_LT(c.velocity().x(), 0.0);  // neighbour on +x, robot moves to -x
  EXPECT_NEAR(c.velocity().y(), 0.0, 1e-12);
}

TEST(NovakController, GivenANeighbourBeyondRd_WhenStepped_ThenCohesionPullsToward) {
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10).robot(1, 10 + 1.1 * kRd, 10).build());
  EXPECT_GT(c.velocity().x(), 0.0);
  EXPECT_NEAR(cmd.heading, 0.0, 1e-12);
  EXPECT_EQ(cmd.mode, Mode::Align);  // Normal mode
  EXPECT_EQ(cmd.hierarchy, kNoHierarchy);
}

TEST(NovakController, GivenAThreat_WhenStepped_ThenActiveModeFleesDirectlyAway) {
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10).threat(12, 12).build());
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_EQ(cmd.hierarchy, 1);
  EXPECT_NEAR(cmd.heading, std::atan2(-1.0, -1.0), 1e-12);
  EXPECT_GT(cmd.speed, 0.0);
}

TEST(NovakController, GivenACloserThreat_WhenStepped_ThenTheEscapeTermIsStronger) {
  auto near_c = make();
  auto far_c = make();
  const Command near_cmd = near_c.step(ViewBuilder().at(10, 10).threat(12, 10).build());
  const Command far_cmd = far_c.step(ViewBuilder().at(10, 10).threat(16, 10).build());
  // a = k_r * (1 - d/range): 2*(1-2/8) = 1.5 vs 2*(1-6/8) = 0.5 m/s^2, one step of 0.1 s
  EXPECT_NEAR(near_cmd.speed, 0.15, 1e-12);
  EXPECT_NEAR(far_cmd.speed, 0.05, 1e-12);
}

TEST(NovakController, GivenAnObstacleAtTheSameDistanceAsAThreat_WhenStepped_ThenItRepelsTheSameWithoutAnEscape) {
  // Threat and obstacles are the same kind of influence; only the threat makes the robot Active.
  auto with_threat = make();
  auto with_obstacle = make();
  with_threat.step(ViewBuilder().at(10, 10).threat(12, 10).build());
  const Command obs = with_obstacle.step(ViewBuilder().at(10, 10).obstacle(13, 10, 1.0).build());  // surface 2 m away
  EXPECT_NEAR((with_threat.velocity() - with_obstacle.velocity()).norm(), 0.0, 1e-12);
  EXPECT_EQ(obs.mode, Mode::Align);
}

TEST(NovakController, GivenAThreatAndAnObstacleOnOppositeSides_WhenStepped_ThenTheEscapeForcesCancel) {
  // The weakness Li & Yang point out: equal repulsions from opposite sides sum to nothing.
  auto c = make();
  const Command cmd = c.step(ViewBuilder().at(10, 10).threat(12, 10).obstacle(7, 10, 1.0).build());
  EXPECT_EQ(cmd.mode, Mode::Escape);
  EXPECT_NEAR(cmd.speed, 0.0, 1e-12);
}

TEST(NovakController, GivenAPersistentThreat_WhenSteppedLong_ThenSpeedStaysWithinVmax) {
  auto c = make();
  double x = 10.0;
  for (int k = 0; k < 200; ++k) {
    const Command cmd = c.step(ViewBuilder().at(x, 10).threat(x + 0.1, 10).robot(1, x - 2.0, 10).time(kDt * k).build());
    EXPECT_LE(cmd.speed, kVmax);
    EXPECT_GE(cmd.speed, 0.0);
  }
  EXPECT_NEAR(c.velocity().norm(), kVmax, 1e-9);  // saturated
  EXPECT_LT(c.velocity().x(), 0.0);               // away from the threat despite the neighbour behind
}

TEST(NovakController, GivenTheThreatGone_WhenSteppedWithNothingInView_ThenBoidsKeepTheirVelocity) {
  auto c = make();
  for (int k = 0; k < 10; ++k) c.step(ViewBuilder().at(10, 10).threat(12, 10).time(kDt * k).build());
  const double fleeing = c.velocity().x();
  ASSERT_LT(fleeing, 0.0);
  const Command after = c.step(ViewBuilder().at(5, 10).time(1.0).build());
  EXPECT_NEAR(c.velocity().x(), fleeing, 1e-12);
  EXPECT_EQ(after.mode, Mode::Align);
}

TEST(NovakController, GivenANeighbourInEscape_WhenNoThreatSensed_ThenPassiveModeAlignsWithTheEscapingNeighbourOnly) {
  // given: an escaping neighbour at rest (0, +Rd) and a calm neighbour moving +x at (0, -Rd);
  // symmetric in y, both on the separation boundary, so only alignment acts along x
  auto passive = make();
  passive.step(ViewBuilder().at(0, 0).robot(1, 0, kRd, Mode::Escape, 1).robot(2, 0, -kRd).time(0.0).build());
  const Command p = passive.step(ViewBuilder().at(0, 0).robot(1, 0, kRd, Mode::Escape, 1).robot(2, 0.1, -kRd).time(kDt).build());
  // and: the same scene where nobody escapes (Normal mode aligns with everyone)
  auto normal = make();
  normal.step(ViewBuilder().at(0, 0).robot(1, 0, kRd).robot(2, 0, -kRd).time(0.0).build());
  normal.step(ViewBuilder().at(0, 0).robot(1, 0, kRd).robot(2, 0.1, -kRd).time(kDt).build());
  // then
  EXPECT_EQ(p.mode, Mode::Follow);
  EXPECT_EQ(p.hierarchy, 2);
  // passive: only cohesion toward the centroid (0.05, 0): v_x = dt * k_c * 0.05
  EXPECT_NEAR(passive.velocity().x(), kDt * 0.1 * 0.05, 1e-12);
  // normal: plus k_a * mean velocity (0.5 m/s): v_x = dt * (0.005 + 0.5 * 0.5)
  EXPECT_NEAR(normal.velocity().x(), kDt * (0.1 * 0.05 + 0.5 * 0.5), 1e-12);
}

TEST(NovakController, GivenNonFiniteInputs_WhenStepped_ThenTheCommandIsFiniteAndBounded) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto c = make();
  const SensorView views[] = {
      ViewBuilder().at(nan, 10).threat(10, 15).build(),
      ViewBuilder().at(10, 10, inf).robot(1, 11, 10, Mode::Escape, 1).build(),
      ViewBuilder().at(10, 10).threat(nan, 15).robot(2, inf, 3).obstacle(12, 10, nan).build(),
      ViewBuilder().at(10, 10).dt(0.0).threat(10, 10).build(),
      ViewBuilder().at(10, 10).dt(nan).robot(3, 10, 10).build(),
      ViewBuilder().at(10, 10).threat(10, 10).robot(4, 10, 10).obstacle(10, 10, 0.5).build(),
  };
  for (const auto& v : views) {
    const Command cmd = c.step(v);
    EXPECT_TRUE(std::isfinite(cmd.heading));
    EXPECT_TRUE(std::isfinite(cmd.speed));
    EXPECT_GE(cmd.speed, 0.0);
    EXPECT_LE(cmd.speed, kVmax);
  }
}

TEST(NovakController, GivenBadParameters_WhenConstructed_ThenItFailsNamingTheField) {
  NovakParams p;
  p.repulsion_range = 0.0;
  try {
    NovakController c(p, kVmax, kRd);
    FAIL() << "no exception";
  } catch (const ParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("novak.repulsion_range"), std::string::npos) << e.what();
  }
  EXPECT_THROW(NovakController(NovakParams{}, kVmax, -1.0), ParamsError);
}

}  // namespace
}  // namespace shoal::agent
