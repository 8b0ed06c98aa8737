#pragma once
// Topic names of the wire contract, in the ROS 2 form: each is the DDS name
// rmw_fastrtps gives the ROS 2 topic /shoal/... ("rt" + the ROS name), so
// `ros2 topic list` shows /shoal/agent_1/sensor and the others. A ROS 2 name
// token may not start with a digit, hence agent_<id>, not agent/<id>.
// Per-agent topics make isolation enforceable: a DDS-Security grant can name
// exactly one robot's topics.

#include <cstdint>
#include <string>

#include "shoal/contract/ros2_names.hpp"

namespace shoal::topics {

/// The ROS 2 names (what a ROS 2 user types).
inline std::string ros_sensor(std::uint32_t id) { return "/shoal/agent_" + std::to_string(id) + "/sensor"; }
inline std::string ros_command(std::uint32_t id) { return "/shoal/agent_" + std::to_string(id) + "/cmd"; }
inline std::string ros_debug(std::uint32_t id) { return "/shoal/agent_" + std::to_string(id) + "/debug"; }
inline constexpr const char* kRosWorldState = "/shoal/world/state";
inline constexpr const char* kRosRunInfo = "/shoal/world/run";
inline constexpr const char* kRosRunEnd = "/shoal/world/end";

/// The DDS topic names shoal's processes use.
inline std::string sensor(std::uint32_t id) { return ros2::dds_topic_name(ros_sensor(id)); }
inline std::string command(std::uint32_t id) { return ros2::dds_topic_name(ros_command(id)); }
inline std::string debug(std::uint32_t id) { return ros2::dds_topic_name(ros_debug(id)); }
inline constexpr const char* kWorldState = "rt/shoal/world/state";
inline constexpr const char* kRunInfo = "rt/shoal/world/run";
inline constexpr const char* kRunEnd = "rt/shoal/world/end";

inline std::string agent_participant(std::uint32_t id) { return "shoal-agent-" + std::to_string(id); }
inline constexpr const char* kWorldParticipant = "shoal-world";
inline constexpr const char* kObserverParticipant = "shoal-observer";

}  // namespace shoal::topics
