#pragma once
// The robot's own R_s and V_max (AgentParams) against the ones the world
// enforces (the scenario's sensing_range and max_speed). The controller plans
// with its own values while the world senses and clamps with the scenario's;
// a run where they differ is neither the parameters' nor the scenario's run.

#include <string>

#include "shoal/agent/controller.hpp"
#include "shoal/agent/params.hpp"

namespace shoal::agent {

/// Empty when both agree; otherwise each disagreeing parameter with both
/// values, e.g. "sensing_range: 7 m in the agent's parameters, 8 m in the scenario".
std::string disagreement_with_world(const AgentParams& p, double world_sensing_range, double world_max_speed);

/// The most neurons an Escape robot's map of the whole arena may have: 1000 m
/// x 1000 m at the default 1 m cells (a 2000 m arena, 4e6 neurons, took
/// 0.45 GB and 1.2 s per step in shoal-sim).
inline constexpr double kMaxArenaMapCells = 1e6;

/// Empty when `method` keeps no arena map (novak, berlinger) or the arena's
/// map at binn.cell_size fits kMaxArenaMapCells; otherwise why not and the
/// cell size that would fit (a larger arena allocated until it failed).
std::string arena_map_too_large(const AgentParams& p, Method method, double arena_width, double arena_height);

}  // namespace shoal::agent
