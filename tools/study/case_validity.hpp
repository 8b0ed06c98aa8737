#pragma once
// Whether a scenario is solvable in principle under the world's success rule
// (every robot still in the swarm at least the danger radius from every threat
// that has appeared): robots clear of obstacles and of each other's threats,
// a robot that senses the first threat, one sensing-connected swarm, and
// enough free ground beyond the danger radius, reachable from the swarm, to
// hold it. Checked on the scenario as the world loads it (boxes and walls
// already turned into circles).

#include <string>

#include "shoal/world/scenario.hpp"

namespace shoal::study {

/// Free ground needed beyond the danger radius, per robot [m^2].
inline constexpr double kRoomPerRobot = 8.0;

struct CaseValidity {
  bool ok = true;
  std::string reason;          ///< the first check that failed; empty when ok
  double room_m2 = 0.0;        ///< largest reachable free region beyond the danger radius [m^2]
  double room_needed_m2 = 0.0; ///< robots x kRoomPerRobot
};

CaseValidity check_case(const world::Scenario& s);

}  // namespace shoal::study
