#pragma once
// The world's one conversion between wire (IDL) and domain types.

#include <cstdint>
#include <string>
#include <vector>

#include <shoal/wire/command.h>
#include <shoal/wire/run.h>
#include <shoal/wire/sensor_view.h>
#include <shoal/wire/world_state.h>

#include "shoal/contract/command.hpp"
#include "shoal/contract/sensor_view.hpp"
#include "shoal/contract/world_state.hpp"

namespace shoal::world_app {

/// Fills `out` (reused across steps to keep its buffers).
void to_wire(const SensorView& v, wire::SensorView& out);
/// The end-of-run marker on an agent's sensor topic.
wire::SensorView end_view(std::uint32_t robot_id, std::int64_t step, const std::string& reason);

/// A command as received. An unknown mode makes it invalid: its speed becomes
/// NaN so that World::advance rejects it like any other malformed command.
Command from_wire(const wire::Command& w);

wire::WorldState to_wire(const WorldState& s);
wire::RunInfo to_wire(const RunInfo& info);
/// `started`: RunInfo was published (the start barrier passed).
wire::RunEnd to_wire(const RunEnd& end, std::int64_t stale_commands, const std::vector<std::uint32_t>& lost_robots,
                     bool started);

}  // namespace shoal::world_app
