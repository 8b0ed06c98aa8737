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
  // The same inputs give the same cells: most Escape steps remember the same threats.
  if (same_inputs(map, arena, threats, params)) return;
  threats_.assign(threats.begin(), threats.end());
  inputs_ = Inputs{map.first_cell(), map.grid().width(), map.grid().height(), arena, params};
  arena_ = arena;
  cells_.clear();
  const auto& g = map.grid();
  // A margin the arena cannot give (narrower than twice it) shrinks to a third of the arena.
  wall_margin_ = std::min(params.wall_margin, std::min(arena.width, arena.height) / 3.0);
  // Each wall-clear cell's distance to its nearest threat, computed once for
  // both passes (contains() computes the same for a point off the lattice).
  nearest_.clear();
  double farthest = 0.0;
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const Eigen::Vector2d p = map.position(Cell{ix, iy});
      if (wall_clearance(arena, p.x(), p.y()) < wall_margin_) continue;
      nearest_.push_back({Cell{ix, iy}, nearest_threat(threats, p.x(), p.y())});
      farthest = std::max(farthest, nearest_.back().distance);
    }
  }
  distance_ = std::min(params.escape_distance, params.reach_fraction * farthest);
  for (const auto& [cell, nearest] : nearest_) {
    if (nearest >= distance_) cells_.push_back(cell);
  }
}

bool SafeGround::same_inputs(const NeuralMap& map, const Arena& arena, std::span<const SensedThreat> threats,
                             const SafeGroundParams& params) const {
  const auto same_threat = [](const SensedThreat& a, const SensedThreat& b) { return a.x == b.x && a.y == b.y; };
  const auto same_params = [](const SafeGroundParams& a, const SafeGroundParams& b) {
    return a.escape_distance == b.escape_distance && a.wall_margin == b.wall_margin &&
           a.reach_fraction == b.reach_fraction;
  };
  return inputs_ && inputs_->first == map.first_cell() && inputs_->width == map.grid().width() &&
         inputs_->height == map.grid().height() && inputs_->arena.width == arena.width &&
         inputs_->arena.height == arena.height && same_params(inputs_->params, params) &&
         std::equal(threats.begin(), threats.end(), threats_.begin(), threats_.end(), same_threat);
}

bool SafeGround::contains(double x, double y) const {
  return wall_clearance(arena_, x, y) >= wall_margin_ && nearest_threat(threats_, x, y) >= distance_;
}

}  // namespace shoal::agent
