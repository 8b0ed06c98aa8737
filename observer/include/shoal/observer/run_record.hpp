#pragma once
// A run as the observer received it: the scenario (RunInfo), every step's
// ground truth, and optional per-robot debug landscapes.

#include <cstdint>
#include <map>
#include <vector>

#include "shoal/contract/world_state.hpp"

namespace shoal::observer {

/// One robot's BINN landscape at one step (from rt/shoal/agent_<id>/debug).
struct LandscapeFrame {
  std::int64_t step = 0;
  int width = 0;
  int height = 0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double cell_size = 0.0;
  std::vector<double> activity;  ///< row-major by y
};

struct RunRecord {
  RunInfo info;
  std::vector<WorldState> states;  ///< in step order
  std::map<std::uint32_t, std::vector<LandscapeFrame>> landscapes;  ///< by robot id
};

}  // namespace shoal::observer
