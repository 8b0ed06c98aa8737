#include "failure_anatomy.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shoal/contract/mode.hpp"
#include "shoal/observer/sensing_groups.hpp"

namespace shoal::study {

FailureAnatomy failure_anatomy(const observer::RunRecord& run) {
  FailureAnatomy a;
  if (run.states.empty()) return a;
  const auto& rs = run.states.back().robots;
  const double t = run.states.back().time_s;
  a.robots = static_cast<int>(rs.size());
  // the swarm as in the lost-members metric
  const observer::SensingGroups groups = observer::sensing_groups(run.states.back(), run.info.sensing_range);
  a.groups = static_cast<int>(groups.sizes.size());
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto& r = rs[i];
    a.max_hierarchy = std::max(a.max_hierarchy, r.hierarchy);
    const bool in_main = groups.in_swarm(i);
    if (!in_main) {
      ++a.cut_off;
      if (r.mode == Mode::Follow) ++a.cut_off_follow;
      if (r.mode == Mode::Align) ++a.cut_off_align;
      if (r.hierarchy > a.robots) ++a.cut_off_runaway_index;
    }
    bool unsafe = false;
    for (const auto& th : run.info.threats) {
      if (th.appear_at_s <= t && std::hypot(r.x - th.x, r.y - th.y) < run.info.danger_radius) unsafe = true;
    }
    if (unsafe) {
      ++a.unsafe;
      if (in_main) ++a.unsafe_in_main_group;
      if (r.mode == Mode::Align) ++a.unsafe_align;
    }
  }
  return a;
}

}  // namespace shoal::study
