// The observer's shoal_msgs CDR encoder (what run.mcap carries) against the
// DDS type support generated from idl/*.idl: the same message gives the same
// bytes, so a recording decodes like the live topic and a ROS 2 node built
// from ros2/shoal_msgs reads what shoal publishes. Values are chosen so that a
// swapped field, a wrong width or a missing alignment pad changes the bytes.

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>

#include "shoal/observer/shoal_msgs.hpp"
#include "shoal/observer_app/convert.hpp"
#include "shoal/world_app/convert.hpp"

namespace shoal {
namespace {

template <class PubSubType, class Wire>
std::vector<std::uint8_t> dds_bytes(Wire& sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

WorldState sample_state() {
  WorldState s;
  s.step = -1234567890123LL;
  s.time_s = 1.0 / 3.0;
  s.robots = {{7, 1.5, -2.25, 0.125, 1.375, Mode::Follow, -3, 0.71, RobotStatus::Active},
              {4000000000U, 1e300, 2e-300, -1.0, 0.0, Mode::Escape, 2147483647, 0.0, RobotStatus::Lost}};
  s.moving_obstacles = {{3, 40.5, 41.5}};
  s.events = {{EventKind::AgentRejoined, 9, -5, "odd"}, {EventKind::ModeChanged, 1, 2, ""},
              {EventKind::CommandClamped, 2, 1LL << 40, "seven!!"}};
  s.escaped = true;
  return s;
}

TEST(ShoalMsgsCdr, GivenAWorldStateThenTheRecordingCarriesTheBytesTheDdsTopicCarries) {
  const WorldState s = sample_state();
  wire::WorldState w = world_app::to_wire(s);
  EXPECT_EQ(observer::shoal_msgs::cdr(s), (dds_bytes<wire::WorldStatePubSubType>(w)));
}

TEST(ShoalMsgsCdr, GivenAnEmptyWorldStateThenTheBytesStillMatch) {
  WorldState s;
  wire::WorldState w = world_app::to_wire(s);
  const auto bytes = observer::shoal_msgs::cdr(s);
  EXPECT_EQ(bytes, (dds_bytes<wire::WorldStatePubSubType>(w)));
  // CDR_LE header, int64 step, float64 time, three empty sequences, bool: 4 + 8 + 8 + 12 + 1.
  EXPECT_EQ(bytes.size(), 33U);
  EXPECT_EQ((std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 4)), (std::vector<std::uint8_t>{0, 1, 0, 0}));
}

TEST(ShoalMsgsCdr, GivenRunInfoThenTheRecordingCarriesTheBytesTheDdsTopicCarries) {
  RunInfo info;
  info.scenario_name = "abc";  // 4 bytes with its NUL, so the next string starts aligned...
  info.scenario_text = "name: x\nrobots: 3\n";  // ...and this one leaves the seed to be padded to 8
  info.seed = 0x0123456789ABCDEFULL;
  info.arena = {70.0, 35.5};
  info.dt_s = 0.1;
  info.t_max_s = 200.0;
  info.danger_radius = 40.0;
  info.sensing_range = 8.0;
  info.robot_radius = 0.2;
  info.max_speed = 1.4;
  info.robot_ids = {1, 2, 30};
  info.obstacles = {{35.0, 33.0, 3.0, 0.0, 0.0, false}, {52.0, 50.0, 2.5, -0.6, 0.1, true}};
  info.threats = {{15.0, 15.0, 0.0}, {41.0, 45.0, 25.0}};
  info.method = "shoal";
  info.params_sha256 = std::string(64, 'f');
  wire::RunInfo w = world_app::to_wire(info);
  EXPECT_EQ(observer::shoal_msgs::cdr(info), (dds_bytes<wire::RunInfoPubSubType>(w)));
}

TEST(ShoalMsgsCdr, GivenADebugFrameThenTheRecordingCarriesTheBytesTheDdsTopicCarries) {
  wire::DebugFrame w;
  w.robot_id(12);
  w.step(99);
  w.width(3);
  w.height(2);
  w.origin_x(0.5);
  w.origin_y(-0.5);
  w.cell_size(1.25);
  w.activity({0.1, -0.2, 0.3, 1.0, -1.0, 0.0});
  w.alpha_attraction(0.625);
  const observer::LandscapeFrame frame = observer_app::from_wire(w);
  EXPECT_EQ(observer::shoal_msgs::cdr_debug_frame(12, frame, 0.625), (dds_bytes<wire::DebugFramePubSubType>(w)));
}

}  // namespace
}  // namespace shoal
