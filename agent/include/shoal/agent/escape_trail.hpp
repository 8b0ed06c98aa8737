#pragma once
// The arena-map neurons the Escape robot has stood on: the one it is on and
// the one before it (for rules.escape_no_return). Forgotten when the robot
// leaves Escape mode, so a later Escape spell starts afresh.

#include <optional>

#include "shoal/agent/neural_map.hpp"

namespace shoal::agent {

class EscapeTrail {
 public:
  /// Records that the robot is on `here`; @return the neuron it came from.
  std::optional<Cell> step(Cell here);
  void reset();

 private:
  std::optional<Cell> cell_;
  std::optional<Cell> came_from_;
};

}  // namespace shoal::agent
