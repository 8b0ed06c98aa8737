// shoal's wire names in the ROS 2 form, against the rules rmw_fastrtps and
// rmw apply (see shoal/contract/ros2_names.hpp): every DDS topic is "rt" + a
// valid full ROS 2 topic name, every type registers as
// shoal_msgs::msg::dds_::<Name>_ and demangles to a message of ros2/shoal_msgs.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>

#include "shoal/contract/ros2_names.hpp"
#include "shoal/contract/topics.hpp"

namespace shoal {
namespace {

TEST(Ros2TopicNames, GivenEveryShoalTopicThenItIsRtAndAValidRosNameThatDemanglesBack) {
  for (const std::uint32_t id : {1U, 9U, 10U, 123U}) {
    for (const auto& [dds, ros] : {std::pair{topics::sensor(id), topics::ros_sensor(id)},
                                   std::pair{topics::command(id), topics::ros_command(id)},
                                   std::pair{topics::debug(id), topics::ros_debug(id)}}) {
      EXPECT_EQ(dds.rfind("rt/", 0), 0U) << dds;
      EXPECT_EQ(ros2::ros_topic_name(dds), ros) << dds;
      EXPECT_EQ(ros2::topic_name_error(ros), "") << ros;
    }
  }
  EXPECT_EQ(topics::sensor(1), "rt/shoal/agent_1/sensor");
  EXPECT_EQ(topics::command(12), "rt/shoal/agent_12/cmd");
  EXPECT_EQ(topics::debug(3), "rt/shoal/agent_3/debug");
  for (const auto& [dds, ros] : {std::pair{topics::kWorldState, topics::kRosWorldState},
                                 std::pair{topics::kRunInfo, topics::kRosRunInfo},
                                 std::pair{topics::kRunEnd, topics::kRosRunEnd}}) {
    EXPECT_EQ(ros2::dds_topic_name(ros), dds);
    EXPECT_EQ(ros2::ros_topic_name(dds), ros);
    EXPECT_EQ(ros2::topic_name_error(ros), "") << ros;
  }
}

TEST(Ros2TopicNames, GivenTheRulesThenNamesRosWouldDropOrRefuseAreCaught) {
  // The old shoal names: no prefix, so rmw_fastrtps hides them; and a token starting with a digit.
  EXPECT_EQ(ros2::ros_topic_name("shoal/agent/1/sensor"), "");
  EXPECT_NE(ros2::topic_name_error("/shoal/agent/1/sensor"), "");
  // The prefix counts only when a '/' follows it.
  EXPECT_EQ(ros2::ros_topic_name("rtx/a"), "");
  EXPECT_EQ(ros2::ros_topic_name("rq/a/b"), "");
  EXPECT_EQ(ros2::ros_topic_name("rt/a/b"), "/a/b");
  EXPECT_NE(ros2::topic_name_error(""), "");
  EXPECT_NE(ros2::topic_name_error("shoal/world/state"), "");
  EXPECT_NE(ros2::topic_name_error("/shoal/world/"), "");
  EXPECT_NE(ros2::topic_name_error("/shoal//world"), "");
  EXPECT_NE(ros2::topic_name_error("/shoal/world-state"), "");
  std::string longest(247, 'a');
  longest[0] = '/';
  EXPECT_EQ(ros2::topic_name_error(longest), "");
  EXPECT_NE(ros2::topic_name_error(longest + "a"), "");
}

TEST(Ros2TypeNames, GivenTheRmwRuleThenTypeNamesMangleAndDemangle) {
  EXPECT_EQ(ros2::dds_type_name("std_msgs", "String"), "std_msgs::msg::dds_::String_");
  EXPECT_EQ(ros2::ros_type_name("std_msgs::msg::dds_::String_"), "std_msgs/msg/String");
  EXPECT_EQ(ros2::ros_type_name("shoal::wire::SensorView"), "shoal::wire::SensorView") << "not a ROS type";
  EXPECT_EQ(ros2::ros_type_name("shoal_msgs::msg::SensorView_"), "shoal_msgs::msg::SensorView_") << "no dds_::";
}

template <class PubSubType>
void expect_ros2_type(const char* message) {
  PubSubType type;
  EXPECT_EQ(std::string(type.getName()), ros2::dds_type_name("shoal_msgs", message));
  const std::string ros = ros2::ros_type_name(type.getName());
  EXPECT_EQ(ros, std::string("shoal_msgs/msg/") + message);
  const std::filesystem::path msg =
      std::filesystem::path(SHOAL_SOURCE_DIR) / "ros2/shoal_msgs/msg" / (std::string(message) + ".msg");
  EXPECT_TRUE(std::filesystem::exists(msg)) << ros << " has no " << msg;
}

TEST(Ros2TypeNames, GivenEveryTopicTypeThenItRegistersUnderItsRos2Name) {
  EXPECT_EQ(std::string(wire::SensorViewPubSubType().getName()), "shoal_msgs::msg::dds_::SensorView_");
  expect_ros2_type<wire::SensorViewPubSubType>("SensorView");
  expect_ros2_type<wire::CommandPubSubType>("Command");
  expect_ros2_type<wire::WorldStatePubSubType>("WorldState");
  expect_ros2_type<wire::RunInfoPubSubType>("RunInfo");
  expect_ros2_type<wire::RunEndPubSubType>("RunEnd");
  expect_ros2_type<wire::DebugFramePubSubType>("DebugFrame");
}

}  // namespace
}  // namespace shoal
