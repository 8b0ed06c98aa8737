#include "shoal/agent/command_neuron.hpp"

#include <array>

namespace shoal::agent {
namespace {

constexpr std::array<Cell, 8> kNeighbours{{{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

template <typename Better>
std::optional<Cell> best_neighbour(const ShuntingGrid& grid, Cell c, Better better, bool skip_obstacles,
                                   std::optional<Cell> skip = {}) {
  std::optional<Cell> best;
  double best_x = 0.0;
  for (const Cell& d : kNeighbours) {
    const Cell n{c.ix + d.ix, c.iy + d.iy};
    if (!grid.contains(n.ix, n.iy)) continue;
    if (skip && n == *skip) continue;
    if (skip_obstacles && grid.input(n.ix, n.iy) < 0.0) continue;  // an obstacle neuron is never a next position
    const double x = grid.activity(n.ix, n.iy);
    if (!better(x, best.has_value(), best_x)) continue;
    best = n;
    best_x = x;
  }
  return best;
}

}  // namespace

std::optional<Cell> attraction_command(const ShuntingGrid& grid, Cell current, CommandRules rules) {
  return best_neighbour(
      grid, current, [](double x, bool have, double best) { return !have || x > best; }, rules.skip_obstacle_cells);
}

std::optional<Cell> repulsion_command(const ShuntingGrid& grid, Cell current, std::optional<Cell> came_from,
                                      CommandRules rules) {
  const auto lowest = [](double x, bool have, double best) { return x >= 0.0 && (!have || x < best); };
  if (came_from) {
    if (const auto other = best_neighbour(grid, current, lowest, rules.skip_obstacle_cells, came_from)) return other;
  }
  const auto lowest_non_negative = best_neighbour(grid, current, lowest, rules.skip_obstacle_cells);
  if (lowest_non_negative) return lowest_non_negative;
  if (!rules.inhibited_fallback) return std::nullopt;
  // eq. (14) has no candidate when every neighbour is inhibited (the robot is
  // in the negative ring of obstacles): take the least inhibited free one, the
  // way out of that ring, rather than stand still.
  return attraction_command(grid, current, rules);
}

double neighbour_negative_activity(const ShuntingGrid& grid, Cell current) {
  double sum = 0.0;
  for (const Cell& d : kNeighbours) {
    const Cell n{current.ix + d.ix, current.iy + d.iy};
    if (!grid.contains(n.ix, n.iy)) continue;
    const double x = grid.activity(n.ix, n.iy);
    if (x < 0.0) sum += -x;
  }
  return sum;
}

}  // namespace shoal::agent
