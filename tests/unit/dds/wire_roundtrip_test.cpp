// Every value crosses the wire exactly: domain -> wire (sender's convert) ->
// CDR bytes (the generated type support) -> wire -> domain (receiver's
// convert). Doubles are compared bit for bit, as the lock-step equivalence
// with shoal-sim depends on it.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>

#include "shoal/agent_app/convert.hpp"
#include "shoal/observer_app/convert.hpp"
#include "shoal/world_app/convert.hpp"

namespace shoal {
namespace {

/// Serializes with the generated type support and reads the bytes back.
template <class PubSubType, class Wire>
Wire through_cdr(Wire& sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  Wire out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

// Values that a lossy path (text, float, rounding) would change.
constexpr double kTiny = std::numeric_limits<double>::denorm_min();
constexpr double kThird = 1.0 / 3.0;
constexpr double kBig = std::numeric_limits<double>::max();

TEST(WireRoundTrip, GivenASensorViewWhenTheWorldSendsItThenTheAgentReadsEveryBit) {
  SensorView v;
  v.robot_id = 12;
  v.step = 123456789012LL;
  v.time_s = 0.1 * 3;
  v.dt_s = kThird;
  v.arena = {70.0, kBig};
  v.self = {kTiny, -0.0, -kThird};
  v.robots = {{3, 1e-300, 2.5, Mode::Follow, 7}, {11, -kThird, kThird, Mode::Escape, 1}};
  v.obstacles = {{40.1, 44.2, -kThird, 1e-300, 0}, {41.0, 44.0, 41.5, 44.0, 4000000000u}};
  v.threats = {{15.0, 15.0}, {kThird, 1e300}};

  wire::SensorView w;
  world_app::to_wire(v, w);
  const SensorView r = agent_app::from_wire(through_cdr<wire::SensorViewPubSubType>(w));

  EXPECT_EQ(r.robot_id, v.robot_id);
  EXPECT_EQ(r.step, v.step);
  EXPECT_EQ(bits(r.time_s), bits(v.time_s));
  EXPECT_EQ(bits(r.dt_s), bits(v.dt_s));
  EXPECT_EQ(bits(r.arena.height), bits(v.arena.height));
  EXPECT_EQ(bits(r.self.x), bits(v.self.x));
  EXPECT_EQ(bits(r.self.y), bits(v.self.y));  // -0.0 stays negative
  EXPECT_EQ(bits(r.self.heading), bits(v.self.heading));
  ASSERT_EQ(r.robots.size(), 2u);
  EXPECT_EQ(r.robots[0].id, 3u);
  EXPECT_EQ(bits(r.robots[0].x), bits(1e-300));
  EXPECT_EQ(r.robots[0].mode, Mode::Follow);
  EXPECT_EQ(r.robots[0].hierarchy, 7);
  EXPECT_EQ(r.robots[1].mode, Mode::Escape);
  EXPECT_EQ(bits(r.robots[1].x), bits(-kThird));
  ASSERT_EQ(r.obstacles.size(), 2u);
  EXPECT_EQ(bits(r.obstacles[0].x0), bits(40.1));
  EXPECT_EQ(bits(r.obstacles[0].y0), bits(44.2));
  EXPECT_EQ(bits(r.obstacles[0].x1), bits(-kThird));
  EXPECT_EQ(bits(r.obstacles[0].y1), bits(1e-300));
  EXPECT_EQ(r.obstacles[0].piece, 0u);
  EXPECT_EQ(r.obstacles[1].piece, 4000000000u);
  ASSERT_EQ(r.threats.size(), 2u);
  EXPECT_EQ(bits(r.threats[1].y), bits(1e300));
}

TEST(WireRoundTrip, GivenAReusedBufferWhenAViewHasFewerEntitiesThenNoStaleEntityRemains) {
  wire::SensorView w;
  SensorView big;
  big.robots.resize(5);
  big.threats.resize(2);
  world_app::to_wire(big, w);
  world_app::to_wire(SensorView{}, w);
  const SensorView r = agent_app::from_wire(through_cdr<wire::SensorViewPubSubType>(w));
  EXPECT_TRUE(r.robots.empty());
  EXPECT_TRUE(r.threats.empty());
}

TEST(WireRoundTrip, GivenTheAgentsReusedViewWhenAViewHasFewerEntitiesThenNoStaleEntityRemains) {
  SensorView big;
  big.robots.resize(5);
  big.obstacles.resize(3);
  big.threats.resize(2);
  wire::SensorView w;
  world_app::to_wire(big, w);
  SensorView reused;
  agent_app::from_wire_into(through_cdr<wire::SensorViewPubSubType>(w), reused);
  ASSERT_EQ(reused.robots.size(), 5u);
  SensorView small;
  small.robot_id = 4;
  small.robots = {{7, 1.0, 2.0, Mode::Follow, 3}};
  world_app::to_wire(small, w);
  agent_app::from_wire_into(through_cdr<wire::SensorViewPubSubType>(w), reused);
  EXPECT_EQ(reused.robot_id, 4u);
  ASSERT_EQ(reused.robots.size(), 1u);
  EXPECT_EQ(reused.robots[0].id, 7u);
  EXPECT_TRUE(reused.obstacles.empty());
  EXPECT_TRUE(reused.threats.empty());
}

TEST(WireRoundTrip, GivenAnEndMarkerWhenSentThenItCarriesTheReason) {
  wire::SensorView w = world_app::end_view(4, 99, "escaped");
  const wire::SensorView r = through_cdr<wire::SensorViewPubSubType>(w);
  EXPECT_EQ(r.kind(), wire::VIEW_END);
  EXPECT_EQ(r.end_reason(), "escaped");
  EXPECT_EQ(r.step(), 99);
}

TEST(WireRoundTrip, GivenACommandWhenTheAgentSendsItThenTheWorldReadsEveryBit) {
  Command c;
  c.robot_id = 9;
  c.step = 77;
  c.heading = -kThird;
  c.speed = kTiny;
  c.mode = Mode::Escape;
  c.hierarchy = 3;
  c.alpha_attraction = 0.1 + 0.2;
  wire::Command w = agent_app::to_wire(c);
  const Command r = world_app::from_wire(through_cdr<wire::CommandPubSubType>(w));
  EXPECT_EQ(r.robot_id, c.robot_id);
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(bits(r.heading), bits(c.heading));
  EXPECT_EQ(bits(r.speed), bits(c.speed));
  EXPECT_EQ(r.mode, c.mode);
  EXPECT_EQ(r.hierarchy, c.hierarchy);
  EXPECT_EQ(bits(r.alpha_attraction), bits(c.alpha_attraction));
}

TEST(WireRoundTrip, GivenACommandWithAnUnknownModeWhenReceivedThenItsSpeedIsInvalid) {
  wire::Command w = agent_app::to_wire(Command{});
  w.mode(static_cast<wire::Mode>(7));
  const Command r = world_app::from_wire(through_cdr<wire::CommandPubSubType>(w));
  EXPECT_TRUE(std::isnan(r.speed));
}

TEST(WireRoundTrip, GivenAHelloWhenSentThenMethodDigestAndTheAgentsLimitsArrive) {
  wire::Command w = agent_app::hello(5, "proposed", "ab12", 7.5, kThird);
  const wire::Command r = through_cdr<wire::CommandPubSubType>(w);
  EXPECT_EQ(r.kind(), wire::COMMAND_HELLO);
  EXPECT_EQ(r.robot_id(), 5u);
  EXPECT_EQ(r.method(), "proposed");
  EXPECT_EQ(r.params_sha256(), "ab12");
  EXPECT_EQ(r.sensing_range(), 7.5);
  EXPECT_EQ(r.max_speed(), kThird);
}

TEST(WireRoundTrip, GivenAWorldStateWhenTheWorldSendsItThenTheObserverReadsEveryField) {
  WorldState s;
  s.step = 41;
  s.time_s = 4.1000000000000005;
  s.robots = {{1, kThird, -kThird, 0.5, 1.4, Mode::Follow, 2, 0.98, RobotStatus::Active},
              {2, 0.0, kTiny, -3.1, 0.0, Mode::Align, kNoHierarchy, 0.5, RobotStatus::Lost}};
  s.moving_obstacles = {{3, 10.5, kThird}};
  s.events = {{EventKind::AgentLost, 2, 0, "no command for step 41 within 5 s"},
              {EventKind::RobotCollision, 1, 2, "a, \"b\""},
              {EventKind::ModeChanged, 1, 2, ""}};
  s.escaped = true;
  wire::WorldState w = world_app::to_wire(s);
  const WorldState r = observer_app::from_wire(through_cdr<wire::WorldStatePubSubType>(w));
  EXPECT_EQ(r.step, s.step);
  EXPECT_EQ(bits(r.time_s), bits(s.time_s));
  ASSERT_EQ(r.robots.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.robots[i].id, s.robots[i].id);
    EXPECT_EQ(bits(r.robots[i].x), bits(s.robots[i].x));
    EXPECT_EQ(bits(r.robots[i].y), bits(s.robots[i].y));
    EXPECT_EQ(bits(r.robots[i].heading), bits(s.robots[i].heading));
    EXPECT_EQ(bits(r.robots[i].speed), bits(s.robots[i].speed));
    EXPECT_EQ(r.robots[i].mode, s.robots[i].mode);
    EXPECT_EQ(r.robots[i].hierarchy, s.robots[i].hierarchy);
    EXPECT_EQ(bits(r.robots[i].alpha_attraction), bits(s.robots[i].alpha_attraction));
    EXPECT_EQ(r.robots[i].status, s.robots[i].status);
  }
  ASSERT_EQ(r.moving_obstacles.size(), 1u);
  EXPECT_EQ(r.moving_obstacles[0].index, 3u);
  EXPECT_EQ(bits(r.moving_obstacles[0].y), bits(kThird));
  ASSERT_EQ(r.events.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.events[i].kind, s.events[i].kind);
    EXPECT_EQ(r.events[i].robot_id, s.events[i].robot_id);
    EXPECT_EQ(r.events[i].other, s.events[i].other);
    EXPECT_EQ(r.events[i].detail, s.events[i].detail);
  }
  EXPECT_TRUE(r.escaped);
}

TEST(WireRoundTrip, GivenEveryEventKindWhenSentThenEachArrivesAsItself) {
  WorldState s;
  for (int k = 0; k <= static_cast<int>(EventKind::ModeChanged); ++k) {
    s.events.push_back({static_cast<EventKind>(k), 0, k, ""});
  }
  wire::WorldState w = world_app::to_wire(s);
  const WorldState r = observer_app::from_wire(through_cdr<wire::WorldStatePubSubType>(w));
  ASSERT_EQ(r.events.size(), s.events.size());
  for (std::size_t i = 0; i < s.events.size(); ++i) EXPECT_EQ(r.events[i].kind, s.events[i].kind);
}

TEST(WireRoundTrip, GivenRunInfoWhenSentThenTheObserverGetsTheScenarioAsRun) {
  RunInfo info;
  info.scenario_name = "static";
  info.scenario_text = "name: static\n# a comment: kept\n";
  info.seed = 0xFFFFFFFFFFFFFFFFull;
  info.arena = {70.0, 60.5};
  info.dt_s = 0.1;
  info.t_max_s = 120.0;
  info.danger_radius = 40.0;
  info.sensing_range = 8.0;
  info.robot_radius = 0.2;
  info.max_speed = 1.4;
  info.robot_ids = {1, 2, 13};
  info.obstacles = {{48.5, 48.5, 1.5, -0.3, kThird, true}};
  ObstacleInfo wall;
  wall.x = 10.0;
  wall.y = kThird;
  wall.radius = 0.25;
  wall.shape = ShapeKind::Wall;
  wall.points = {{-5.0, 0.0}, {5.0, kThird}};
  wall.waypoints = {{20.0, 1e-300}, {30.0, 5.0}};
  wall.path_speed = 0.7;
  wall.loop = true;
  info.obstacles.push_back(wall);
  ObstacleInfo triangle;
  triangle.shape = ShapeKind::Polygon;
  triangle.points = {{0.0, 0.0}, {1.0, 0.0}, {0.0, kThird}};
  info.obstacles.push_back(triangle);
  info.threats = {{15.0, 15.0, 0.0}, {50.0, 20.0, 12.5}};
  info.method = "proposed";
  info.params_sha256 = "1ca9";
  wire::RunInfo w = world_app::to_wire(info);
  const RunInfo r = observer_app::from_wire(through_cdr<wire::RunInfoPubSubType>(w));
  EXPECT_EQ(r.scenario_name, info.scenario_name);
  EXPECT_EQ(r.scenario_text, info.scenario_text);
  EXPECT_EQ(r.seed, info.seed);
  EXPECT_EQ(bits(r.arena.height), bits(60.5));
  EXPECT_EQ(bits(r.dt_s), bits(0.1));
  EXPECT_EQ(bits(r.max_speed), bits(1.4));
  EXPECT_EQ(r.robot_ids, info.robot_ids);
  ASSERT_EQ(r.obstacles.size(), 3u);
  EXPECT_EQ(bits(r.obstacles[0].vy), bits(kThird));
  EXPECT_TRUE(r.obstacles[0].bounce);
  EXPECT_EQ(r.obstacles[0].shape, ShapeKind::Circle);
  EXPECT_EQ(r.obstacles[1].shape, ShapeKind::Wall);
  EXPECT_EQ(bits(r.obstacles[1].radius), bits(0.25));
  ASSERT_EQ(r.obstacles[1].points.size(), 2u);
  EXPECT_EQ(bits(r.obstacles[1].points[1].y), bits(kThird));
  ASSERT_EQ(r.obstacles[1].waypoints.size(), 2u);
  EXPECT_EQ(bits(r.obstacles[1].waypoints[0].y), bits(1e-300));
  EXPECT_EQ(bits(r.obstacles[1].path_speed), bits(0.7));
  EXPECT_TRUE(r.obstacles[1].loop);
  EXPECT_EQ(r.obstacles[2].shape, ShapeKind::Polygon);
  EXPECT_EQ(r.obstacles[2].points, triangle.points);
  ASSERT_EQ(r.threats.size(), 2u);
  EXPECT_EQ(bits(r.threats[1].appear_at_s), bits(12.5));
  EXPECT_EQ(r.method, "proposed");
  EXPECT_EQ(r.params_sha256, "1ca9");
}

TEST(WireRoundTrip, GivenARunEndWhenSentThenTransportCountsArrive) {
  wire::RunEnd w = world_app::to_wire(RunEnd{460, 46.0, "escaped"}, 12, {5, 7}, true);
  const observer_app::EndMarker r = observer_app::from_wire(through_cdr<wire::RunEndPubSubType>(w));
  EXPECT_EQ(r.end.steps, 460);
  EXPECT_EQ(r.end.reason, "escaped");
  EXPECT_EQ(r.stale_commands, 12);
  EXPECT_EQ(r.lost_robots, (std::vector<std::uint32_t>{5, 7}));
  EXPECT_TRUE(r.started);
}

TEST(WireRoundTrip, GivenALargeLandscapeWhenSentThenEveryCellArrives) {
  agent::DebugSnapshot snap;
  snap.width = 70;
  snap.height = 70;
  snap.origin_x = 0.5;
  snap.origin_y = 0.5;
  snap.cell_size = 1.0;
  for (int i = 0; i < 70 * 70; ++i) snap.activity.push_back(std::pow(1.0 / 13.0, i % 300) * (i % 2 ? -1 : 1));
  wire::DebugFrame w = agent_app::to_wire(3, 120, snap);
  const observer::LandscapeFrame r = observer_app::from_wire(through_cdr<wire::DebugFramePubSubType>(w));
  EXPECT_EQ(r.step, 120);
  EXPECT_EQ(r.width, 70);
  EXPECT_EQ(r.height, 70);
  ASSERT_EQ(r.activity.size(), snap.activity.size());
  for (std::size_t i = 0; i < r.activity.size(); ++i) ASSERT_EQ(bits(r.activity[i]), bits(snap.activity[i])) << i;
}

}  // namespace
}  // namespace shoal
