#pragma once
// The observer's one conversion between wire (IDL) and domain types.

#include <cstdint>
#include <vector>

#include <shoal/wire/debug_frame.h>
#include <shoal/wire/run.h>
#include <shoal/wire/world_state.h>

#include "shoal/contract/world_state.hpp"
#include "shoal/observer/run_record.hpp"

namespace shoal::observer_app {

/// RunEnd and what the world adds about the transport.
struct EndMarker {
  RunEnd end;
  std::int64_t stale_commands = 0;
  std::vector<std::uint32_t> lost_robots;
  bool started = false;  ///< RunInfo was published
};

/// Values outside the IDL enumerations (only a faulty peer sends them) read
/// as the safest value: mode Align, status Lost, event CommandRejected, and an
/// obstacle shape its points cannot make reads as a circle.
WorldState from_wire(const wire::WorldState& w);
RunInfo from_wire(const wire::RunInfo& w);
EndMarker from_wire(const wire::RunEnd& w);
observer::LandscapeFrame from_wire(const wire::DebugFrame& w);

}  // namespace shoal::observer_app
