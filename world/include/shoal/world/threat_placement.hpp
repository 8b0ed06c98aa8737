#pragma once
// Where a `beside_swarm` threat appears: beside the swarm as it is at that
// moment, so that a scenario can say "a threat appears 10 m to the swarm's
// left" wherever the swarm has gone (the new threat of the paper's Fig. 6).

#include <functional>

#include "shoal/contract/sensor_view.hpp"
#include "shoal/world/scenario.hpp"

namespace shoal::world {

/// The swarm as the world sees it: centroid of the robots still in it and the
/// unit direction of its course.
struct SwarmCourse {
  Vec2 centroid;
  Vec2 direction{1.0, 0.0};
  double left_edge = 0.0;   ///< outermost robot's offset to the left of the centroid [m], >= 0
  double right_edge = 0.0;  ///< outermost robot's offset to the right [m], >= 0
};

/// Clearance a placed threat keeps from the walls and from obstacles [m].
inline constexpr double kThreatClearance = 2.0;

/// centroid + ahead * direction + (edge + side) * left normal, the edge on
/// the side's side of the swarm; the mirrored side if
/// that point is within kThreatClearance of a wall or `blocked`; otherwise the
/// first point moved inside the arena's clearance.
Vec2 place_beside_swarm(const BesideSwarm& place, const SwarmCourse& swarm, const Arena& arena,
                        const std::function<bool(Vec2)>& blocked);

}  // namespace shoal::world
