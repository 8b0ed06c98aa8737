#pragma once
// A scenario as the world runs it: arena, robots, threats, obstacles, timing.
// Shapes (boxes, walls) are already turned into circles by the loader.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shoal/contract/sensor_view.hpp"
#include "shoal/contract/world_state.hpp"

namespace shoal::world {

struct RobotSpawn {
  std::uint32_t id = 0;
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  ///< [rad]
};

/// A threat placed where the swarm is when it appears (`beside_swarm:` in the
/// YAML) rather than at a fixed point: `ahead` metres along the swarm's course
/// (its centroid's displacement over the last `course_window` seconds) from
/// its centroid, and `side` metres beyond the swarm's edge on its left
/// (negative: right), the edge being its outermost robot on that side. If
/// that point is outside the arena or in an obstacle, the other side is
/// tried, then the point is moved into the arena.
struct BesideSwarm {
  double ahead = 0.0;          ///< [m]
  double side = 0.0;           ///< [m] beyond the swarm's edge, positive to the left of the course
  double course_window = 3.0;  ///< [s]
};

struct Scenario {
  std::string name;
  std::string source_text;     ///< the YAML as read
  std::string source_path;
  std::uint64_t seed = 0;      ///< used for random placement
  Arena arena{70.0, 70.0};
  double dt = 0.1;             ///< control period [s]
  double t_max = 120.0;        ///< [s]
  double end_after_escape = 10.0;  ///< run on this long once escaped [s]
  /// The success radius of the metric (scenario key `safe_distance`): a robot
  /// this far from every threat is safe; all safe = escaped [m]. Not the
  /// agent's d_s (forces.safe_distance), which is how far its Escape robot flees.
  double danger_radius = 20.0;
  double sensing_range = 8.0;  ///< R_s [m]
  double robot_radius = 0.2;   ///< [m]
  double max_speed = 1.4;      ///< V_max enforced by the world [m/s]
  std::vector<RobotSpawn> robots;     ///< sorted by id
  std::vector<ThreatInfo> threats;   ///< a beside_swarm threat's x, y: the arena centre until it appears
  std::vector<std::optional<BesideSwarm>> threat_placements;  ///< one per threat; empty: fixed position
  std::vector<ObstacleInfo> obstacles;
};

}  // namespace shoal::world
