#pragma once
// The robot's own R_s and V_max (AgentParams) against the ones the world
// enforces (the scenario's sensing_range and max_speed). The controller plans
// with its own values while the world senses and clamps with the scenario's;
// a run where they differ is neither the parameters' nor the scenario's run.

#include <string>

#include "shoal/agent/params.hpp"

namespace shoal::agent {

/// Empty when both agree; otherwise each disagreeing parameter with both
/// values, e.g. "sensing_range: 7 m in the agent's parameters, 8 m in the scenario".
std::string disagreement_with_world(const AgentParams& p, double world_sensing_range, double world_max_speed);

}  // namespace shoal::agent
