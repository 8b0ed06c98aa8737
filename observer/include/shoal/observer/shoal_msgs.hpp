#pragma once
// shoal's messages as the shoal_msgs ROS 2 interface package defines them
// (ros2/shoal_msgs/msg): their CDR payloads, byte for byte what the DDS type
// support of idl/*.idl puts on the wire, and their ros2msg schema text.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shoal/contract/world_state.hpp"
#include "shoal/observer/run_record.hpp"

namespace shoal::observer::shoal_msgs {

std::vector<std::uint8_t> cdr(const WorldState& state);
std::vector<std::uint8_t> cdr(const RunInfo& info);
/// A DebugFrame from a recorded landscape; alpha_attraction as the robot reported it that step.
std::vector<std::uint8_t> cdr_debug_frame(std::uint32_t robot_id, const LandscapeFrame& frame,
                                          double alpha_attraction);

/// The ros2msg schema of shoal_msgs/msg/<type> (MCAP schema encoding "ros2msg"): its
/// .msg text, then each message it uses, each after a line of 80 '=' and "MSG: shoal_msgs/<Name>".
/// @throws std::invalid_argument for a type the package does not define
std::string ros2msg_schema(std::string_view type);

}  // namespace shoal::observer::shoal_msgs
