#pragma once
// Safe ground for the Escape robot (rules.escape_to_safe_ground): the part of
// the arena where its swarm can stop. A cell is safe when its centre lies at
// least `wall_margin` from the arena walls and at least the escape distance
// from every threat the robot remembers. Where no cell is that far (a small
// arena, a threat in the middle), the escape distance shrinks to
// `reach_fraction` of the farthest any wall-clear cell gets. The robot knows
// the arena (its geofence) and its own remembered threats: nothing else.

#include <optional>
#include <span>
#include <vector>

#include "shoal/agent/neural_map.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent {

struct SafeGroundParams {
  double escape_distance = 35.0;  ///< wanted distance from every threat [m]
  double wall_margin = 8.0;       ///< clearance from the arena walls [m]
  double reach_fraction = 0.9;    ///< share of the farthest reachable distance, when less than wanted
};

class SafeGround {
 public:
  /// Recomputes the safe cells of `map` (a map covering `arena`).
  void update(const NeuralMap& map, const Arena& arena, std::span<const SensedThreat> threats,
              const SafeGroundParams& params);

  const std::vector<Cell>& cells() const { return cells_; }
  /// The distance from the threats a safe cell has at least [m].
  double distance() const { return distance_; }
  /// Whether the point (x, y) is on safe ground (by the same rule as the cells).
  bool contains(double x, double y) const;

 private:
  bool same_inputs(const NeuralMap& map, const Arena& arena, std::span<const SensedThreat> threats,
                   const SafeGroundParams& params) const;

  struct Inputs {  ///< what the last update was computed from, besides threats_
    Cell first;
    int width, height;
    Arena arena;
    SafeGroundParams params;
  };
  struct CellDistance {
    Cell cell;
    double distance;
  };
  std::optional<Inputs> inputs_;
  std::vector<CellDistance> nearest_;  ///< scratch of update(), kept to reuse its storage
  std::vector<Cell> cells_;
  std::vector<SensedThreat> threats_;
  Arena arena_;
  double distance_ = 0.0;
  double wall_margin_ = 0.0;
};

}  // namespace shoal::agent
