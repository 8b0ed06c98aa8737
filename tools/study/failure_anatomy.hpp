#pragma once
// Where a run's robots ended, to explain failures from the recorded ground
// truth: which robots are cut off from the swarm (outside the largest group
// of robots within R_s of each other, as the lost-members metric counts
// them), which are still within the danger radius of a threat, and what
// mode and hierarchy index they show.

#include <cstdint>

#include "shoal/observer/run_record.hpp"

namespace shoal::study {

struct FailureAnatomy {
  int robots = 0;
  int cut_off = 0;              ///< outside the largest sensing-connected group at the end
  int cut_off_follow = 0;       ///< ... of them in Follow mode
  int cut_off_align = 0;        ///< ... of them in Align mode (never recruited)
  int cut_off_runaway_index = 0;  ///< ... of them with a hierarchy index above the number of robots
  int groups = 0;               ///< sensing-connected groups at the end
  int unsafe = 0;               ///< nearer than the danger radius to a threat that has appeared
  int unsafe_in_main_group = 0;
  int unsafe_align = 0;         ///< ... still in Align mode (never recruited)
  std::int32_t max_hierarchy = 0;
};

FailureAnatomy failure_anatomy(const observer::RunRecord& run);

}  // namespace shoal::study
