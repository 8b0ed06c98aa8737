#pragma once
// The agent's one conversion between wire (IDL) and domain types.

#include <cstdint>
#include <string>

#include <shoal/wire/command.h>
#include <shoal/wire/debug_frame.h>
#include <shoal/wire/sensor_view.h>

#include "shoal/agent/controller.hpp"
#include "shoal/contract/command.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent_app {

/// An unknown mode on the wire reads as Align (the world never sends one).
SensorView from_wire(const wire::SensorView& w);
/// The same into `v`, reusing its storage (an agent converts one view per step).
void from_wire_into(const wire::SensorView& w, SensorView& v);
wire::Command to_wire(const Command& c);
wire::Command hello(std::uint32_t robot_id, const std::string& method, const std::string& params_sha256,
                    double sensing_range, double max_speed);
wire::DebugFrame to_wire(std::uint32_t robot_id, std::int64_t step, const agent::DebugSnapshot& s);

}  // namespace shoal::agent_app
