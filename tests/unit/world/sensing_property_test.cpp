// Property: sensing never returns anything beyond R_s, returns everything
// within it, and the bucket-grid index gives exactly the brute-force views,
// over many random worlds (robots, static and moving obstacles, threats).
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "scenario_builder.hpp"
#include "shoal/world/shape.hpp"
#include "shoal/world/world.hpp"

namespace shoal::world {
namespace {

using test::command;
using test::ScenarioBuilder;

/// A random world: size, R_s, counts and placements all drawn from the seed;
/// half the robots sit on multiples of R_s (bucket edges of the index).
Scenario random_world(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double w = 20.0 + 100.0 * u(rng), h = 20.0 + 100.0 * u(rng);
  const double rs = 2.0 + 10.0 * u(rng);
  ScenarioBuilder b;
  b.arena(w, h).sensing_range(rs).t_max(1000.0);
  const int robots = 2 + static_cast<int>(u(rng) * 120);
  for (int i = 0; i < robots; ++i) {
    double x = 0.2 + (w - 0.4) * u(rng), y = 0.2 + (h - 0.4) * u(rng);
    if (i % 2 == 0) {
      x = std::clamp(rs * std::round(x / rs), 0.2, w - 0.2);
      y = std::clamp(rs * std::round(y / rs), 0.2, h - 0.2);
    }
    b.robot(static_cast<std::uint32_t>(3 * i + 1), x, y, 2.0 * M_PI * u(rng));
  }
  const int obstacles = static_cast<int>(u(rng) * 40);
  for (int k = 0; k < obstacles; ++k) {
    const bool moving = u(rng) < 0.3;
    const double r = u(rng) < 0.1 ? rs * (1.0 + 2.0 * u(rng)) : 0.2 + 2.0 * u(rng);  // some larger than R_s
    b.obstacle(w * u(rng), h * u(rng), r, moving ? 3.0 * (u(rng) - 0.5) : 0.0, moving ? 3.0 * (u(rng) - 0.5) : 0.0,
               u(rng) < 0.5);
  }
  const int boxes = static_cast<int>(u(rng) * 6);
  for (int k = 0; k < boxes; ++k) {
    const bool moving = u(rng) < 0.4;
    const double x = w * u(rng), y = h * u(rng);
    b.obstacle(test::box(x, y, x + 0.3 + 12.0 * u(rng), y + 0.3 + 4.0 * u(rng), moving ? 2.0 * (u(rng) - 0.5) : 0.0,
                         moving ? 2.0 * (u(rng) - 0.5) : 0.0, true));
  }
  const int threats = 1 + static_cast<int>(u(rng) * 5);
  for (int k = 0; k < threats; ++k) b.threat(w * u(rng), h * u(rng), u(rng) < 0.5 ? 0.0 : 3.0 * u(rng));
  return b.build();
}

void expect_same_view(const SensorView& a, const SensorView& b, const std::string& where) {
  ASSERT_EQ(a.robot_id, b.robot_id) << where;
  ASSERT_EQ(a.step, b.step) << where;
  ASSERT_EQ(a.self.x, b.self.x) << where;
  ASSERT_EQ(a.self.y, b.self.y) << where;
  ASSERT_EQ(a.robots.size(), b.robots.size()) << where;
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    ASSERT_EQ(a.robots[i].id, b.robots[i].id) << where;
    ASSERT_EQ(a.robots[i].x, b.robots[i].x) << where;
    ASSERT_EQ(a.robots[i].y, b.robots[i].y) << where;
    ASSERT_EQ(a.robots[i].mode, b.robots[i].mode) << where;
    ASSERT_EQ(a.robots[i].hierarchy, b.robots[i].hierarchy) << where;
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size()) << where;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    ASSERT_EQ(a.obstacles[i].x0, b.obstacles[i].x0) << where;
    ASSERT_EQ(a.obstacles[i].y0, b.obstacles[i].y0) << where;
    ASSERT_EQ(a.obstacles[i].x1, b.obstacles[i].x1) << where;
    ASSERT_EQ(a.obstacles[i].y1, b.obstacles[i].y1) << where;
    ASSERT_EQ(a.obstacles[i].piece, b.obstacles[i].piece) << where;
  }
  ASSERT_EQ(a.threats.size(), b.threats.size()) << where;
  for (std::size_t i = 0; i < a.threats.size(); ++i) {
    ASSERT_EQ(a.threats[i].x, b.threats[i].x) << where;
    ASSERT_EQ(a.threats[i].y, b.threats[i].y) << where;
  }
}

TEST(SensingProperty, GivenRandomWorlds_WhenEveryRobotSenses_ThenNothingLiesBeyondRsEverythingWithinIsSeenAndBothIndicesAgree) {
  long checked_robots = 0, checked_obstacles = 0, checked_threats = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scenario sc = random_world(seed);
    World grid(sc, SensingIndex::Grid);
    World brute(sc, SensingIndex::BruteForce);
    const double R = sc.sensing_range;
    const double tol = 1e-9 * R;  // borderline cases may go either way by an ulp
    std::mt19937_64 rng(seed * 1000);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SensorView reused;
    for (int step = 0; step < 12; ++step) {
      std::vector<Pose> poses;
      for (std::size_t j = 0; j < grid.robot_count(); ++j) poses.push_back(grid.sense(j).self);
      for (std::size_t i = 0; i < grid.robot_count(); ++i) {
        const SensorView v = grid.sense(i);
        const std::string where = "seed " + std::to_string(seed) + " step " + std::to_string(step) + " robot " +
                                  std::to_string(v.robot_id);
        expect_same_view(v, brute.sense(i), where);
        // a view reused from robot to robot (sense_into) holds this robot's lists alone
        grid.sense_into(i, reused);
        expect_same_view(reused, v, where + " (reused view)");
        if (testing::Test::HasFatalFailure()) return;
        const double sx = v.self.x, sy = v.self.y;
        // nothing beyond R_s, and never itself
        for (const auto& r : v.robots) {
          ASSERT_NE(r.id, v.robot_id) << where;
          ASSERT_LE(std::hypot(r.x - sx, r.y - sy), R + tol) << where;
          ++checked_robots;
        }
        for (const auto& o : v.obstacles) {
          ASSERT_LE(std::hypot(o.x0 - sx, o.y0 - sy), R + tol) << where << ": obstacle boundary beyond R_s";
          ASSERT_LE(std::hypot(o.x1 - sx, o.y1 - sy), R + tol) << where << ": obstacle boundary beyond R_s";
          ++checked_obstacles;
        }
        for (const auto& t : v.threats) {
          ASSERT_LE(std::hypot(t.x - sx, t.y - sy), R + tol) << where;
          ++checked_threats;
        }
        // and everything clearly within R_s is there
        std::size_t robots_within = 0;
        for (std::size_t j = 0; j < grid.robot_count(); ++j) {
          if (j == i) continue;
          if (std::hypot(poses[j].x - sx, poses[j].y - sy) < R - tol) ++robots_within;
        }
        ASSERT_GE(v.robots.size(), robots_within) << where;
        // (moving obstacles only at step 0, where their position is known here;
        // later, agreement with the brute-force scan covers them)
        // every obstacle whose boundary comes within R_s gives at least one piece
        // (curves are sensed as chords, up to kChordDeviation off the curve)
        std::size_t obstacles_within = 0;
        for (const auto& o : sc.obstacles) {
          if (step > 0 && moves(o)) continue;
          if (std::abs(signed_distance(shape_of(o), {sx, sy})) < R - kChordDeviation) ++obstacles_within;
        }
        const std::size_t pieces = v.obstacles.empty() ? 0 : v.obstacles.back().piece + 1;
        ASSERT_GE(pieces, obstacles_within) << where;
        std::size_t threats_within = 0;
        for (const auto& t : sc.threats)
          if (grid.time() + 1e-9 >= t.appear_at_s && std::hypot(t.x - sx, t.y - sy) < R - tol) ++threats_within;
        ASSERT_EQ(v.threats.size(), threats_within) << where;
      }
      // random motion, the same for both worlds
      std::vector<std::optional<Command>> cmds(grid.robot_count());
      for (std::size_t i = 0; i < cmds.size(); ++i)
        cmds[i] = command(grid.robot_id(i), grid.step(), 2.0 * M_PI * u(rng), 1.4 * u(rng));
      const WorldState a = grid.advance(cmds);
      const WorldState b = brute.advance(cmds);
      ASSERT_EQ(a.events.size(), b.events.size()) << "seed " << seed;
    }
  }
  // the property was exercised, not vacuous
  EXPECT_GT(checked_robots, 10000);
  EXPECT_GT(checked_obstacles, 1000);
  EXPECT_GT(checked_threats, 100);
}

}  // namespace
}  // namespace shoal::world
