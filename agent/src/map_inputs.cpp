#include "shoal/agent/map_inputs.hpp"

#include <algorithm>
#include <cmath>

namespace shoal::agent {

void stamp_obstacles(NeuralMap& map, const SensorView& view, double value) {
  for (const auto& o : view.obstacles) map.set_segment_input(o.x0, o.y0, o.x1, o.y1, value);
}

void stamp_robot_bodies(NeuralMap& map, const SensorView& view, double reach, double value,
                        std::span<const SensedRobot> except) {
  for (const auto& r : view.robots) {
    const double d = std::hypot(r.x - view.self.x, r.y - view.self.y);
    if (!(d > 0.0 && d <= reach)) continue;
    if (std::any_of(except.begin(), except.end(), [&](const SensedRobot& t) { return t.id == r.id; })) continue;
    map.set_point_input(r.x, r.y, value);
  }
}

int stamp_close_robots(NeuralMap& map, const SensorView& view, double reach, double value, double body_reach,
                       std::optional<Mode> only) {
  int close = 0;
  for (const auto& r : view.robots) {
    const double d = std::hypot(r.x - view.self.x, r.y - view.self.y);
    if (!(d > 0.0 && d <= reach) || (only && r.mode != *only)) continue;
    ++close;
    map.set_point_input(r.x, r.y, d <= body_reach ? -value : value);
  }
  return close;
}

void set_point_or_towards(NeuralMap& map, const Pose& self, double x, double y, double value) {
  if (map.cell_at(x, y)) {
    map.set_point_input(x, y, value);
    return;
  }
  const Eigen::Vector2d from(self.x, self.y), to(x, y);
  const Eigen::Vector2d lo = map.position(Cell{0, 0});
  const Eigen::Vector2d hi = map.position(Cell{map.grid().width() - 1, map.grid().height() - 1});
  double t = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double d = to[k] - from[k];
    if (d > 0.0 && to[k] > hi[k]) t = std::min(t, (hi[k] - from[k]) / d);
    if (d < 0.0 && to[k] < lo[k]) t = std::min(t, (lo[k] - from[k]) / d);
  }
  const Eigen::Vector2d p = from + std::max(t, 0.0) * (to - from);
  if (map.cell_at(p.x(), p.y())) {
    map.set_point_input(p.x(), p.y(), value);
  } else {  // rounding at the border: the nearest neuron inside
    const Eigen::Vector2d q = p.cwiseMax(lo).cwiseMin(hi);
    map.set_point_input(q.x(), q.y(), value);
  }
}

}  // namespace shoal::agent
