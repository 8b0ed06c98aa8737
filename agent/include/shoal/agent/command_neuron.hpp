#pragma once
// The command neuron among the 8 neighbours of the robot's current neuron:
// eq. (11) the maximum for attraction, eq. (14) the minimum non-negative for
// repulsion. Neighbours are visited in a fixed order, so ties resolve the
// same way everywhere (E, NE, N, NW, W, SW, S, SE; the first wins).
// With rules.skip_obstacle_cells, obstacle neurons (negative external input)
// are never candidates: the paper relies on their negative activity for that,
// which fails when every neighbour is negative.

#include <optional>

#include "shoal/agent/neural_map.hpp"

namespace shoal::agent {

/// The choices of the command neuron the paper does not make (ShoalRules).
struct CommandRules {
  bool skip_obstacle_cells = true;  ///< a neuron with negative input is never a candidate
  bool inhibited_fallback = true;   ///< eq. (14) without a candidate takes the least inhibited neighbour
};

/// eq. (11): the neighbour with the largest activity (none if no neighbour is
/// on the map and free of obstacles).
std::optional<Cell> attraction_command(const ShuntingGrid& grid, Cell current, CommandRules rules = {});

/// eq. (14): the neighbour with the smallest activity x_l >= 0. When every
/// free neighbour is negative (inside the inhibited ring around obstacles)
/// eq. (14) has no candidate; then (rules.inhibited_fallback) the least
/// negative free neighbour, else none.
/// With came_from (the neuron the robot was on before this one), that neuron
/// is a candidate only when no other is: two neighbouring neurons that are
/// each other's lowest would otherwise hold the robot between them for good.
std::optional<Cell> repulsion_command(const ShuntingGrid& grid, Cell current, std::optional<Cell> came_from = {},
                                      CommandRules rules = {});

/// sum over the 8 neighbours of [x_l]-, the obstacle term of eq. (25).
double neighbour_negative_activity(const ShuntingGrid& grid, Cell current);

}  // namespace shoal::agent
