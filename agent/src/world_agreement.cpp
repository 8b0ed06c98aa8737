#include "shoal/agent/world_agreement.hpp"

#include <algorithm>
#include <cmath>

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

std::string arena_map_too_large(const AgentParams& p, Method method, double arena_width, double arena_height) {
  if (method == Method::Novak || method == Method::Berlinger) return {};
  const double cell = p.binn.cell_size;
  // as NeuralMap::covering counts them
  const double cells = std::max(1.0, std::ceil(arena_width / cell - 1e-9)) * std::max(1.0, std::ceil(arena_height / cell - 1e-9));
  if (cells <= kMaxArenaMapCells) return {};
  const double fits = std::sqrt(arena_width * arena_height / kMaxArenaMapCells);
  return fmt::format(
      "the arena ({} m x {} m) needs {:.0f} neurons for an Escape robot's map at binn.cell_size {} m, more than the "
      "{:.0f} an agent holds; use a coarser map (binn.cell_size {:.4g} m or more, binn.r0 in [cell_size, 2 cell_size)) "
      "or a smaller arena",
      arena_width, arena_height, cells, cell, kMaxArenaMapCells, std::ceil(fits * 1000.0) / 1000.0);
}

}  // namespace shoal::agent
