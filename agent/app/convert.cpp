#include "shoal/agent_app/convert.hpp"

#include "shoal/dds/wire_enums.hpp"

namespace shoal::agent_app {

SensorView from_wire(const wire::SensorView& w) {
  SensorView v;
  from_wire_into(w, v);
  return v;
}

void from_wire_into(const wire::SensorView& w, SensorView& v) {
  v.robots.clear();
  v.obstacles.clear();
  v.threats.clear();
  v.robot_id = w.robot_id();
  v.step = w.step();
  v.time_s = w.time_s();
  v.dt_s = w.dt_s();
  v.arena = Arena{w.arena().width(), w.arena().height()};
  v.self = Pose{w.self().x(), w.self().y(), w.self().heading()};
  v.robots.reserve(w.robots().size());
  for (const auto& r : w.robots()) {
    v.robots.push_back(SensedRobot{r.id(), r.x(), r.y(), dds::from_wire(r.mode()).value_or(Mode::Align), r.hierarchy()});
  }
  v.obstacles.reserve(w.obstacles().size());
  for (const auto& o : w.obstacles()) v.obstacles.push_back(SensedObstacle{o.x0(), o.y0(), o.x1(), o.y1(), o.piece()});
  v.threats.reserve(w.threats().size());
  for (const auto& t : w.threats()) v.threats.push_back(SensedThreat{t.x(), t.y()});
}

wire::Command to_wire(const Command& c) {
  wire::Command w;
  w.kind(wire::COMMAND_STEP);
  w.robot_id(c.robot_id);
  w.step(c.step);
  w.heading(c.heading);
  w.speed(c.speed);
  w.mode(dds::to_wire(c.mode));
  w.hierarchy(c.hierarchy);
  w.alpha_attraction(c.alpha_attraction);
  return w;
}

wire::Command hello(std::uint32_t robot_id, const std::string& method, const std::string& params_sha256,
                    double sensing_range, double max_speed) {
  wire::Command w;
  w.kind(wire::COMMAND_HELLO);
  w.robot_id(robot_id);
  w.step(-1);
  w.method(method);
  w.params_sha256(params_sha256);
  w.sensing_range(sensing_range);
  w.max_speed(max_speed);
  return w;
}

wire::DebugFrame to_wire(std::uint32_t robot_id, std::int64_t step, const agent::DebugSnapshot& s) {
  wire::DebugFrame w;
  w.robot_id(robot_id);
  w.step(step);
  w.width(s.width);
  w.height(s.height);
  w.origin_x(s.origin_x);
  w.origin_y(s.origin_y);
  w.cell_size(s.cell_size);
  w.activity(s.activity);
  w.alpha_attraction(s.alpha_attraction);
  return w;
}

}  // namespace shoal::agent_app
