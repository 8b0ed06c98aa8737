#include "shoal/observer_app/convert.hpp"

#include "shoal/dds/wire_enums.hpp"

namespace shoal::observer_app {

WorldState from_wire(const wire::WorldState& w) {
  WorldState s;
  s.step = w.step();
  s.time_s = w.time_s();
  s.robots.reserve(w.robots().size());
  for (const auto& r : w.robots()) {
    RobotState x;
    x.id = r.id();
    x.x = r.x();
    x.y = r.y();
    x.heading = r.heading();
    x.speed = r.speed();
    x.mode = dds::from_wire(r.mode()).value_or(Mode::Align);
    x.hierarchy = r.hierarchy();
    x.alpha_attraction = r.alpha_attraction();
    x.status = dds::from_wire(r.status()).value_or(RobotStatus::Lost);
    s.robots.push_back(x);
  }
  s.moving_obstacles.reserve(w.moving_obstacles().size());
  for (const auto& o : w.moving_obstacles()) s.moving_obstacles.push_back(ObstaclePosition{o.index(), o.x(), o.y()});
  s.events.reserve(w.events().size());
  for (const auto& e : w.events()) {
    s.events.push_back(WorldEvent{dds::from_wire(e.kind()).value_or(EventKind::CommandRejected), e.robot_id(),
                                  e.other(), e.detail()});
  }
  s.escaped = w.escaped();
  return s;
}

RunInfo from_wire(const wire::RunInfo& w) {
  RunInfo info;
  info.scenario_name = w.scenario_name();
  info.scenario_text = w.scenario_text();
  info.seed = w.seed();
  info.arena = Arena{w.arena().width(), w.arena().height()};
  info.dt_s = w.dt_s();
  info.t_max_s = w.t_max_s();
  info.danger_radius = w.safe_distance();
  info.sensing_range = w.sensing_range();
  info.robot_radius = w.robot_radius();
  info.max_speed = w.max_speed();
  info.robot_ids = w.robot_ids();
  for (const auto& o : w.obstacles()) {
    ObstacleInfo x{o.x(), o.y(), o.radius(), o.vx(), o.vy(), o.bounce()};
    for (const auto& p : o.points()) x.points.push_back({p.x(), p.y()});
    for (const auto& p : o.waypoints()) x.waypoints.push_back({p.x(), p.y()});
    x.path_speed = o.path_speed();
    x.loop = o.path_loop();
    // a shape the points cannot make (only a faulty peer sends one) reads as a circle
    if (o.shape() == wire::SHAPE_POLYGON && x.points.size() >= 3) {
      x.shape = ShapeKind::Polygon;
    } else if (o.shape() == wire::SHAPE_WALL && x.points.size() == 2) {
      x.shape = ShapeKind::Wall;
    } else {
      x.points.clear();
    }
    info.obstacles.push_back(std::move(x));
  }
  for (const auto& t : w.threats()) info.threats.push_back(ThreatInfo{t.x(), t.y(), t.appear_at_s()});
  info.method = w.method();
  info.params_sha256 = w.params_sha256();
  return info;
}

EndMarker from_wire(const wire::RunEnd& w) {
  return EndMarker{RunEnd{w.steps(), w.time_s(), w.reason()}, w.stale_commands(), w.lost_robots(), w.started()};
}

observer::LandscapeFrame from_wire(const wire::DebugFrame& w) {
  observer::LandscapeFrame f;
  f.step = w.step();
  f.width = w.width();
  f.height = w.height();
  f.origin_x = w.origin_x();
  f.origin_y = w.origin_y();
  f.cell_size = w.cell_size();
  f.activity = w.activity();
  return f;
}

}  // namespace shoal::observer_app
