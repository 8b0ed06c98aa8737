#include "shoal/world/threat_placement.hpp"

#include <algorithm>
#include <array>

namespace shoal::world {

Vec2 place_beside_swarm(const BesideSwarm& place, const SwarmCourse& swarm, const Arena& arena,
                        const std::function<bool(Vec2)>& blocked) {
  const Vec2 h = swarm.direction;
  const Vec2 left{-h.y, h.x};
  const auto at = [&](double side) {
    const double off = side >= 0.0 ? swarm.left_edge + side : -(swarm.right_edge - side);
    return Vec2{swarm.centroid.x + place.ahead * h.x + off * left.x, swarm.centroid.y + place.ahead * h.y + off * left.y};
  };
  const double m = kThreatClearance;
  const auto inside = [&](Vec2 p) { return p.x >= m && p.y >= m && p.x <= arena.width - m && p.y <= arena.height - m; };
  const std::array<Vec2, 2> tries{at(place.side), at(-place.side)};
  for (const Vec2& p : tries) {
    if (inside(p) && !blocked(p)) return p;
  }
  return Vec2{std::clamp(tries[0].x, std::min(m, arena.width / 2.0), std::max(arena.width - m, arena.width / 2.0)),
              std::clamp(tries[0].y, std::min(m, arena.height / 2.0), std::max(arena.height - m, arena.height / 2.0))};
}

}  // namespace shoal::world
