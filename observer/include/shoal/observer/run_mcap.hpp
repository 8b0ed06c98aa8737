#pragma once
// run.mcap: a recorded run as Foxglove, PlotJuggler and the ROS 2 MCAP tools
// open it. Channels /shoal/world/run (RunInfo, once), /shoal/world/state
// (WorldState, every step) and /shoal/agent_<id>/debug (DebugFrame, when
// landscapes were recorded) carry CDR payloads with shoal_msgs ros2msg
// schemas; /shoal/scene (foxglove.SceneUpdate: arena, robots, obstacles,
// appeared threats with their danger radius) and /shoal/agent_<id>/landscape
// (foxglove.Grid) are JSON for Foxglove's 3D panel. Log times are run time
// (time_s) in nanoseconds.

#include <cstdint>
#include <filesystem>

#include "shoal/observer/run_record.hpp"

namespace shoal::observer {

struct McapCounts {
  std::uint64_t messages = 0;
  std::uint32_t channels = 0;
};

/// @throws std::runtime_error when the file cannot be written
McapCounts write_run_mcap(const RunRecord& run, const std::filesystem::path& path);

}  // namespace shoal::observer
