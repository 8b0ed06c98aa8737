#pragma once
// Builds a world::Scenario in code for world tests:
//   ScenarioBuilder().arena(20, 10).robot(1, 5, 5).threat(2, 2, 0.0).build()

#include <cstdint>

#include "shoal/contract/command.hpp"
#include "shoal/world/scenario.hpp"

namespace shoal::world::test {

class ScenarioBuilder {
 public:
  ScenarioBuilder() {
    s_.name = "built";
    s_.arena = Arena{20.0, 20.0};
    s_.dt = 0.1;
    s_.t_max = 100.0;
    s_.end_after_escape = 10.0;
    s_.danger_radius = 40.0;
    s_.sensing_range = 8.0;
    s_.robot_radius = 0.2;
    s_.max_speed = 1.4;
  }
  ScenarioBuilder& arena(double w, double h) {
    s_.arena = Arena{w, h};
    return *this;
  }
  ScenarioBuilder& dt(double v) {
    s_.dt = v;
    return *this;
  }
  ScenarioBuilder& t_max(double v) {
    s_.t_max = v;
    return *this;
  }
  ScenarioBuilder& end_after_escape(double v) {
    s_.end_after_escape = v;
    return *this;
  }
  ScenarioBuilder& danger_radius(double v) {
    s_.danger_radius = v;
    return *this;
  }
  ScenarioBuilder& sensing_range(double v) {
    s_.sensing_range = v;
    return *this;
  }
  ScenarioBuilder& max_speed(double v) {
    s_.max_speed = v;
    return *this;
  }
  ScenarioBuilder& robot(std::uint32_t id, double x, double y, double heading = 0.0) {
    s_.robots.push_back(RobotSpawn{id, x, y, heading});
    return *this;
  }
  ScenarioBuilder& threat(double x, double y, double appear_at = 0.0) {
    s_.threats.push_back(ThreatInfo{x, y, appear_at});
    return *this;
  }
  ScenarioBuilder& obstacle(double x, double y, double r, double vx = 0.0, double vy = 0.0, bool bounce = false) {
    s_.obstacles.push_back(ObstacleInfo{x, y, r, vx, vy, bounce});
    return *this;
  }
  /// Any obstacle, e.g. a polygon or a wall (see box()).
  ScenarioBuilder& obstacle(ObstacleInfo o) {
    s_.obstacles.push_back(std::move(o));
    return *this;
  }
  Scenario build() const { return s_; }

 private:
  Scenario s_;
};

/// The axis-aligned box [x0, x1] x [y0, y1] as the loader makes it: a polygon
/// about its centre.
inline ObstacleInfo box(double x0, double y0, double x1, double y1, double vx = 0.0, double vy = 0.0,
                        bool bounce = false) {
  ObstacleInfo o;
  o.shape = ShapeKind::Polygon;
  o.x = 0.5 * (x0 + x1);
  o.y = 0.5 * (y0 + y1);
  const double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
  o.points = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  o.vx = vx;
  o.vy = vy;
  o.bounce = bounce;
  return o;
}

/// A valid command for robot `id` at step `k`.
inline Command command(std::uint32_t id, std::int64_t k, double heading, double speed, Mode mode = Mode::Align,
                       std::int32_t hierarchy = kNoHierarchy, double alpha = 0.5) {
  Command c;
  c.robot_id = id;
  c.step = k;
  c.heading = heading;
  c.speed = speed;
  c.mode = mode;
  c.hierarchy = hierarchy;
  c.alpha_attraction = alpha;
  return c;
}

}  // namespace shoal::world::test
