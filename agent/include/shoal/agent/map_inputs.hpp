#pragma once
// External inputs I_k stamped on a robot's neural maps from what it senses
// (eq. 10 and 13): obstacles, other robots' bodies, places it remembers.

#include <optional>
#include <span>

#include "shoal/agent/neural_map.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent {

/// Every sensed piece of obstacle boundary: `value` on the cells whose square
/// holds a point of the segment (NeuralMap::set_segment_input).
void stamp_obstacles(NeuralMap& map, const SensorView& view, double value);

/// Robots within `reach` of the robot are bodies in the way: `value` at
/// their cell, except the robots in `except` (its attraction targets).
void stamp_robot_bodies(NeuralMap& map, const SensorView& view, double reach, double value,
                        std::span<const SensedRobot> except = {});

/// eq. (13)'s sources on a repulsion map: each robot within `reach` (R_d),
/// of mode `only` when given, is +`value` at its cell, or -`value` (a body in
/// the way) when it is nearer than `body_reach` (negative: never).
/// @return how many robots it stamped
int stamp_close_robots(NeuralMap& map, const SensorView& view, double reach, double value, double body_reach,
                       std::optional<Mode> only = std::nullopt);

/// Sets I at (x, y), or, when it lies beyond the map, at the map cell on the
/// way to it from the robot: a place the robot remembers is still a direction.
void set_point_or_towards(NeuralMap& map, const Pose& self, double x, double y, double value);

}  // namespace shoal::agent
