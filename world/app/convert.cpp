#include "shoal/world_app/convert.hpp"

#include <limits>

#include "shoal/dds/wire_enums.hpp"

namespace shoal::world_app {

void to_wire(const SensorView& v, wire::SensorView& out) {
  out.kind(wire::VIEW_STEP);
  out.robot_id(v.robot_id);
  out.step(v.step);
  out.time_s(v.time_s);
  out.dt_s(v.dt_s);
  out.arena().width(v.arena.width);
  out.arena().height(v.arena.height);
  out.self().x(v.self.x);
  out.self().y(v.self.y);
  out.self().heading(v.self.heading);
  auto& robots = out.robots();
  robots.resize(v.robots.size());
  for (std::size_t i = 0; i < v.robots.size(); ++i) {
    const auto& r = v.robots[i];
    robots[i].id(r.id);
    robots[i].x(r.x);
    robots[i].y(r.y);
    robots[i].mode(dds::to_wire(r.mode));
    robots[i].hierarchy(r.hierarchy);
  }
  auto& obstacles = out.obstacles();
  obstacles.resize(v.obstacles.size());
  for (std::size_t i = 0; i < v.obstacles.size(); ++i) {
    obstacles[i].x0(v.obstacles[i].x0);
    obstacles[i].y0(v.obstacles[i].y0);
    obstacles[i].x1(v.obstacles[i].x1);
    obstacles[i].y1(v.obstacles[i].y1);
    obstacles[i].piece(v.obstacles[i].piece);
  }
  auto& threats = out.threats();
  threats.resize(v.threats.size());
  for (std::size_t i = 0; i < v.threats.size(); ++i) {
    threats[i].x(v.threats[i].x);
    threats[i].y(v.threats[i].y);
  }
  out.end_reason().clear();
}

wire::SensorView end_view(std::uint32_t robot_id, std::int64_t step, const std::string& reason) {
  wire::SensorView w;
  w.kind(wire::VIEW_END);
  w.robot_id(robot_id);
  w.step(step);
  w.end_reason(reason);
  return w;
}

Command from_wire(const wire::Command& w) {
  Command c;
  c.robot_id = w.robot_id();
  c.step = w.step();
  c.heading = w.heading();
  c.speed = w.speed();
  c.hierarchy = w.hierarchy();
  c.alpha_attraction = w.alpha_attraction();
  if (const auto mode = dds::from_wire(w.mode())) {
    c.mode = *mode;
  } else {
    c.speed = std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

wire::WorldState to_wire(const WorldState& s) {
  wire::WorldState w;
  w.step(s.step);
  w.time_s(s.time_s);
  w.robots().reserve(s.robots.size());
  for (const auto& r : s.robots) {
    wire::RobotState x;
    x.id(r.id);
    x.x(r.x);
    x.y(r.y);
    x.heading(r.heading);
    x.speed(r.speed);
    x.mode(dds::to_wire(r.mode));
    x.hierarchy(r.hierarchy);
    x.alpha_attraction(r.alpha_attraction);
    x.status(dds::to_wire(r.status));
    w.robots().push_back(std::move(x));
  }
  w.moving_obstacles().reserve(s.moving_obstacles.size());
  for (const auto& o : s.moving_obstacles) {
    wire::ObstaclePosition x;
    x.index(o.index);
    x.x(o.x);
    x.y(o.y);
    w.moving_obstacles().push_back(x);
  }
  w.events().reserve(s.events.size());
  for (const auto& e : s.events) {
    wire::WorldEvent x;
    x.kind(dds::to_wire(e.kind));
    x.robot_id(e.robot_id);
    x.other(e.other);
    x.detail(e.detail);
    w.events().push_back(std::move(x));
  }
  w.escaped(s.escaped);
  return w;
}

wire::RunInfo to_wire(const RunInfo& info) {
  wire::RunInfo w;
  w.scenario_name(info.scenario_name);
  w.scenario_text(info.scenario_text);
  w.seed(info.seed);
  w.arena().width(info.arena.width);
  w.arena().height(info.arena.height);
  w.dt_s(info.dt_s);
  w.t_max_s(info.t_max_s);
  w.safe_distance(info.danger_radius);
  w.sensing_range(info.sensing_range);
  w.robot_radius(info.robot_radius);
  w.max_speed(info.max_speed);
  w.robot_ids(info.robot_ids);
  for (const auto& o : info.obstacles) {
    wire::ObstacleInfo x;
    x.x(o.x);
    x.y(o.y);
    x.radius(o.radius);
    x.vx(o.vx);
    x.vy(o.vy);
    x.bounce(o.bounce);
    switch (o.shape) {
      case ShapeKind::Circle: x.shape(wire::SHAPE_CIRCLE); break;
      case ShapeKind::Polygon: x.shape(wire::SHAPE_POLYGON); break;
      case ShapeKind::Wall: x.shape(wire::SHAPE_WALL); break;
    }
    for (const Vec2& p : o.points) {
      wire::Vec2 q;
      q.x(p.x);
      q.y(p.y);
      x.points().push_back(q);
    }
    for (const Vec2& p : o.waypoints) {
      wire::Vec2 q;
      q.x(p.x);
      q.y(p.y);
      x.waypoints().push_back(q);
    }
    x.path_speed(o.path_speed);
    x.path_loop(o.loop);
    w.obstacles().push_back(x);
  }
  for (const auto& t : info.threats) {
    wire::ThreatInfo x;
    x.x(t.x);
    x.y(t.y);
    x.appear_at_s(t.appear_at_s);
    w.threats().push_back(x);
  }
  w.method(info.method);
  w.params_sha256(info.params_sha256);
  return w;
}

wire::RunEnd to_wire(const RunEnd& end, std::int64_t stale_commands, const std::vector<std::uint32_t>& lost_robots,
                     bool started) {
  wire::RunEnd w;
  w.steps(end.steps);
  w.time_s(end.time_s);
  w.reason(end.reason);
  w.stale_commands(stale_commands);
  w.lost_robots(lost_robots);
  w.started(started);
  return w;
}

}  // namespace shoal::world_app
