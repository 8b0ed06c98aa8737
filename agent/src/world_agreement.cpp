#include "shoal/agent/world_agreement.hpp"

#include <fmt/format.h>

namespace shoal::agent {

std::string disagreement_with_world(const AgentParams& p, double world_sensing_range, double world_max_speed) {
  std::string out;
  auto compare = [&](const char* key, double agent, double world, const char* unit) {
    if (agent == world) return;
    if (!out.empty()) out += "; ";
    out += fmt::format("{}: {} {} in the agent's parameters, {} {} in the scenario", key, agent, unit, world, unit);
  };
  compare("sensing_range", p.sensing_range, world_sensing_range, "m");
  compare("max_speed", p.max_speed, world_max_speed, "m/s");
  return out;
}

}  // namespace shoal::agent
