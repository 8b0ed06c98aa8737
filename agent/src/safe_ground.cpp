#include "shoal/agent/safe_ground.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shoal::agent {
namespace {

double nearest_threat(std::span<const SensedThreat> threats, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : threats) best = std::min(best, std::hypot(t.x - x, t.y - y));
  return best;
}

double wall_clearance(const Arena& a, double x, double y) {
  return std::min({x, a.width - x, y, a.height - y});
}

}  // namespace

void SafeGround::update(const NeuralMap& map, const Arena& arena, std::span<const SensedThreat> threats,
                        const SafeGroundParams& params) {
  threats_.assign(threats.begin(), threats.end());
  arena_ = arena;
  cells_.clear();
  const auto& g = map.grid();
  // A margin the arena cannot give (narrower than twice it) shrinks to a third of the arena.
  wall_margin_ = std::min(params.wall_margin, std::min(arena.width, arena.height) / 3.0);
  double farthest = 0.0;
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const Eigen::Vector2d p = map.position(Cell{ix, iy});
      if (wall_clearance(arena, p.x(), p.y()) < wall_margin_) continue;
      farthest = std::max(farthest, nearest_threat(threats, p.x(), p.y()));
    }
  }
  distance_ = std::min(params.escape_distance, params.reach_fraction * farthest);
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const Eigen::Vector2d p = map.position(Cell{ix, iy});
      if (contains(p.x(), p.y())) cells_.push_back(Cell{ix, iy});
    }
  }
}

bool SafeGround::contains(double x, double y) const {
  return wall_clearance(arena_, x, y) >= wall_margin_ && nearest_threat(threats_, x, y) >= distance_;
}

}  // namespace shoal::agent
