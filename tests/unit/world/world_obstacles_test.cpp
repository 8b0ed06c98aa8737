// Obstacles as exact rigid bodies in the world: contact measured to the true
// surface, a bouncing box that keeps its shape, paths through waypoints, and
// what a robot senses of a shape.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "scenario_builder.hpp"
#include "shoal/world/shape.hpp"
#include "shoal/world/world.hpp"

namespace shoal::world {
namespace {

using test::box;
using test::command;
using test::ScenarioBuilder;

int count(const WorldState& s, EventKind kind) {
  int n = 0;
  for (const auto& e : s.events) n += e.kind == kind;
  return n;
}

WorldState drive(World& w, double heading, double speed) {
  std::vector<std::optional<Command>> cmds(w.robot_count());
  cmds[0] = command(w.robot_id(0), w.step(), heading, speed);
  return w.advance(cmds);
}

// Twice the area enclosed by sensed segments (shoelace over the segments of a closed piece).
double sensed_area(const SensorView& v) {
  double twice = 0.0;
  for (const auto& o : v.obstacles) twice += o.x0 * o.y1 - o.y0 * o.x1;
  return 0.5 * twice;
}

// A robot drives along the bottom edge of the box [10, 14] x [10, 12], from
// well before its left corner to well past its right one, `gap` below the edge
// (centre to edge). Returns the number of contact onsets.
int slide_under_box(double gap) {
  World w(ScenarioBuilder().arena(30, 30).robot(1, 6.0, 10.0 - gap).obstacle(box(10, 10, 14, 12)).build());
  int contacts = 0;
  for (int k = 0; k < 90; ++k) contacts += count(drive(w, 0.0, 1.4), EventKind::ObstacleCollision);
  EXPECT_GT(w.sense(0).self.x, 17.0);
  return contacts;
}

TEST(WorldObstacles, GivenABoxReachingFarBeyondTheArena_WhenSensedAndTouched_ThenItIsFoundLikeAnyOther) {
  // A 1e11 m box (a fuzz input): kept out of the sensing grid, whose query
  // window would otherwise span (1e11 / R_s)^2 cells and never end.
  World w(ScenarioBuilder()
              .arena(30, 30)
              .robot(1, 10.0, 10.0)
              .obstacle(box(12.0, 8.0, 1e11, 12.0))
              .obstacle(box(4.0, 4.0, 5.0, 5.0))
              .build());
  const SensorView v = w.sense(0);
  ASSERT_FALSE(v.obstacles.empty());
  double nearest_x = 1e300;
  for (const auto& o : v.obstacles) nearest_x = std::min({nearest_x, o.x0, o.x1});
  EXPECT_NEAR(nearest_x, 4.0, 1e-9);  // the small box, still found through the grid
  bool big_face = false;
  for (const auto& o : v.obstacles) big_face = big_face || (o.x0 == 12.0 && o.x1 == 12.0);
  EXPECT_TRUE(big_face) << "the huge box's near face at x = 12 is not sensed";
  int contacts = 0;
  for (int k = 0; k < 30; ++k) contacts += count(drive(w, 0.0, 1.4), EventKind::ObstacleCollision);
  EXPECT_EQ(contacts, 1);  // it drives into the huge box's face
}

TEST(WorldObstacles, GivenARobotSlidingAlongABoxEdgeAtPoint2Clearance_WhenDriven_ThenItTouchesNothing) {
  EXPECT_EQ(slide_under_box(0.2 + 0.2), 0);  // robot radius 0.2 plus 0.2 m clearance
}

TEST(WorldObstacles, GivenARobotSlidingAlongABoxEdgeOverlappingItByPoint1_WhenDriven_ThenItTouches) {
  // 0.1 m overlap: the centre 0.1 m below the edge. The old 1 m circles left
  // 0.21 m scallops between their tops here, so this counted no contact.
  EXPECT_EQ(slide_under_box(0.2 - 0.1), 1);
}

TEST(WorldObstacles, GivenARobotPassingABoxCorner_WhenItsDiskJustMissesTheCorner_ThenNoContact) {
  // heading at 45 degrees towards the corner (14, 10) of the box but offset so
  // the closest approach to the corner is 0.21 m, just beyond the radius
  const double off = 0.21 * std::sqrt(2.0);
  World w(ScenarioBuilder().arena(30, 30).robot(1, 12.0 + off, 8.0).obstacle(box(10, 10, 14, 12)).build());
  int contacts = 0;
  for (int k = 0; k < 100; ++k) contacts += count(drive(w, M_PI / 4.0, 0.5), EventKind::ObstacleCollision);
  EXPECT_EQ(contacts, 0);
}

TEST(WorldObstacles, GivenABouncingBox_WhenRunLong_ThenItStaysOneRigidBodyOfTheSameShapeAndArea) {
  // a 3 x 1 box bouncing round a 20 x 20 arena; one robot sensing the whole arena
  World w(ScenarioBuilder()
              .arena(20, 20)
              .sensing_range(100.0)
              .robot(1, 0.5, 19.5)
              .obstacle(box(8, 8, 11, 9, 1.3, 0.7, true))
              .build());
  int flips_x = 0, flips_y = 0;
  double last_x = 9.5, last_y = 8.5, last_dx = 0.0, last_dy = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const WorldState s = w.advance(std::vector<std::optional<Command>>(1));
    ASSERT_EQ(s.moving_obstacles.size(), 1u);
    const double x = s.moving_obstacles[0].x, y = s.moving_obstacles[0].y;
    const double dx = x - last_x, dy = y - last_y;
    flips_x += k > 1 && dx * last_dx < 0.0;
    flips_y += k > 1 && dy * last_dy < 0.0;
    last_x = x;
    last_y = y;
    last_dx = dx;
    last_dy = dy;
    // the body never goes beyond a wall by more than one step's travel
    ASSERT_GE(x - 1.5, -1.3 * 0.1 - 1e-9);
    ASSERT_LE(x + 1.5, 20.0 + 1.3 * 0.1 + 1e-9);
    ASSERT_GE(y - 0.5, -0.7 * 0.1 - 1e-9);
    ASSERT_LE(y + 0.5, 20.0 + 0.7 * 0.1 + 1e-9);
    if (k % 500 == 0) {
      // its sensed outline: four corners, 3 x 1, where the world says it is
      const SensorView v = w.sense(0);
      ASSERT_EQ(v.obstacles.size(), 4u);
      EXPECT_NEAR(sensed_area(v), 3.0, 1e-9);
      for (const auto& o : v.obstacles) {
        const double len = std::hypot(o.x1 - o.x0, o.y1 - o.y0);
        EXPECT_TRUE(std::abs(len - 3.0) < 1e-9 || std::abs(len - 1.0) < 1e-9) << len;
      }
    }
  }
  EXPECT_GE(flips_x, 10);  // it really bounced, on both axes, many times
  EXPECT_GE(flips_y, 5);
}

TEST(WorldObstacles, GivenAPathThatLoops_WhenAdvanced_ThenTheObstacleVisitsEachWaypointAtItsSpeedAndReturns) {
  ObstacleInfo o;
  o.x = 5.0;
  o.y = 5.0;
  o.radius = 1.0;
  o.waypoints = {{15.0, 5.0}, {15.0, 10.0}};
  o.path_speed = 2.0;
  o.loop = true;
  World w(ScenarioBuilder().arena(30, 30).robot(1, 28.0, 28.0).obstacle(o).build());
  std::vector<Vec2> at;
  for (int k = 0; k <= 160; ++k) {
    const WorldState s = w.advance(std::vector<std::optional<Command>>(1));
    at.push_back({s.moving_obstacles[0].x, s.moving_obstacles[0].y});
  }
  // 10 m to the first waypoint at 2 m/s: there at 5 s (step 50); 5 m more at 7.5 s;
  // back along the diagonal (sqrt 125 m) to the start at 7.5 + 5.59 s
  EXPECT_NEAR(at[25].x, 10.0, 1e-9);
  EXPECT_NEAR(at[50].x, 15.0, 1e-9);
  EXPECT_NEAR(at[50].y, 5.0, 1e-9);
  EXPECT_NEAR(at[75].y, 10.0, 1e-9);
  const double back = 7.5 + std::sqrt(125.0) / 2.0;
  const int k_back = static_cast<int>(std::ceil(back / 0.1));
  EXPECT_NEAR(at[static_cast<std::size_t>(k_back)].y, 5.0, 0.2);
  EXPECT_GT(at[static_cast<std::size_t>(k_back) + 10].x, 5.0);  // and round again
  for (std::size_t k = 1; k < at.size(); ++k) {
    EXPECT_LE(std::hypot(at[k].x - at[k - 1].x, at[k].y - at[k - 1].y), 2.0 * 0.1 + 1e-9);
  }
}

TEST(WorldObstacles, GivenAPathThatDoesNotLoop_WhenItsEndIsReached_ThenTheObstacleStaysThere) {
  ObstacleInfo o = box(4, 4, 6, 6);
  o.waypoints = {{10.0, 5.0}};
  o.path_speed = 1.0;
  World w(ScenarioBuilder().arena(30, 30).robot(1, 28.0, 28.0).obstacle(o).build());
  WorldState s;
  for (int k = 0; k < 100; ++k) s = w.advance(std::vector<std::optional<Command>>(1));
  EXPECT_DOUBLE_EQ(s.moving_obstacles[0].x, 10.0);
  EXPECT_DOUBLE_EQ(s.moving_obstacles[0].y, 5.0);
}

TEST(WorldObstacles, GivenABigCircleMostlyBeyondRange_WhenSensed_ThenOnlyTheArcWithinRangeArrives) {
  // a circle of radius 20 whose near edge is 2 m away: the old view sent the whole disk
  World w(ScenarioBuilder().arena(100, 100).sensing_range(8.0).robot(1, 50.0, 28.0).obstacle(50.0, 50.0, 20.0).build());
  const SensorView v = w.sense(0);
  ASSERT_FALSE(v.obstacles.empty());
  for (const auto& o : v.obstacles) {
    EXPECT_LE(std::hypot(o.x0 - 50.0, o.y0 - 28.0), 8.0 + 1e-9);
    EXPECT_LE(std::hypot(o.x1 - 50.0, o.y1 - 28.0), 8.0 + 1e-9);
    EXPECT_NEAR(std::hypot(o.x0 - 50.0, o.y0 - 50.0), 20.0, kChordDeviation);
  }
  EXPECT_EQ(v.obstacles.back().piece, 0u);  // one connected arc
}

TEST(WorldObstacles, GivenAnLShapedPolygon_WhenARobotSitsInItsNotch_ThenItIsNotInContact) {
  ObstacleInfo ell;
  ell.shape = ShapeKind::Polygon;
  ell.x = 12.0;
  ell.y = 12.0;
  ell.points = {{-2, -2}, {2, -2}, {2, 0}, {0, 0}, {0, 2}, {-2, 2}};  // [10,14]^2 less [12,14]x[12,14]
  World w(ScenarioBuilder().arena(30, 30).robot(1, 13.0, 13.0).obstacle(ell).build());
  EXPECT_EQ(count(drive(w, 0.0, 0.0), EventKind::ObstacleCollision), 0);
  World inside(ScenarioBuilder().arena(30, 30).robot(1, 11.0, 13.0).obstacle(ell).build());
  EXPECT_EQ(count(drive(inside, 0.0, 0.0), EventKind::ObstacleCollision), 1);
}

}  // namespace
}  // namespace shoal::world
