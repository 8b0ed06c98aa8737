#include "controller_target.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "byte_reader.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/agent/params.hpp"

namespace shoal::fuzz {
namespace {

constexpr int kMaxViews = 12;
constexpr int kMaxRobots = 14;
constexpr int kMaxObstacles = 8;
constexpr int kMaxThreats = 3;

[[noreturn]] void violated(const std::string& what, const SensorView& v, int method) {
  std::fprintf(stderr, "controller property violated (method %d, step %lld, robot %u at (%g, %g)): %s\n", method,
               static_cast<long long>(v.step), v.robot_id, v.self.x, v.self.y, what.c_str());
  std::abort();
}

SensorView next_view(ByteReader& in, const SensorView& previous, double range, bool first) {
  SensorView v;
  v.robot_id = previous.robot_id;
  v.arena = previous.arena;
  v.dt_s = previous.dt_s;
  v.step = first ? in.integer(0, 5) : previous.step + (in.byte() % 8 == 0 ? in.integer(0, 50) : 1);
  v.time_s = static_cast<double>(v.step) * v.dt_s;
  const double margin = 2.0;
  v.self.x = in.number(-margin, v.arena.width + margin);
  v.self.y = in.number(-margin, v.arena.height + margin);
  v.self.heading = in.number(-20.0, 20.0);
  const double reach = range + margin;
  const auto near = [&](double c) { return c + in.number(-reach, reach); };
  const int robots = static_cast<int>(in.integer(0, kMaxRobots));
  for (int i = 0; i < robots; ++i) {
    SensedRobot r;
    r.id = static_cast<std::uint32_t>(in.integer(0, 20));
    const bool on_top = in.byte() % 10 == 0;  // zero distance to the robot itself
    r.x = on_top ? v.self.x : near(v.self.x);
    r.y = on_top ? v.self.y : near(v.self.y);
    r.mode = static_cast<Mode>(in.integer(0, 2));
    switch (in.byte() % 4) {
      case 0: r.hierarchy = kNoHierarchy; break;
      case 1: r.hierarchy = static_cast<std::int32_t>(in.integer(-3, 20)); break;
      case 2: r.hierarchy = std::numeric_limits<std::int32_t>::max(); break;
      default: r.hierarchy = std::numeric_limits<std::int32_t>::min(); break;
    }
    v.robots.push_back(r);
  }
  const int obstacles = static_cast<int>(in.integer(0, kMaxObstacles));
  for (int i = 0; i < obstacles; ++i) {
    v.obstacles.push_back(SensedObstacle{near(v.self.x), near(v.self.y), near(v.self.x), near(v.self.y),
                                         static_cast<std::uint32_t>(in.integer(0, kMaxObstacles))});
  }
  const int threats = static_cast<int>(in.integer(0, kMaxThreats));
  for (int i = 0; i < threats; ++i) {
    const bool on_top = in.byte() % 10 == 0;
    v.threats.push_back(on_top ? SensedThreat{v.self.x, v.self.y} : SensedThreat{near(v.self.x), near(v.self.y)});
  }
  return v;
}

void check(const Command& c, const SensorView& v, const agent::Controller& controller, const agent::AgentParams& p,
           int method) {
  if (!std::isfinite(c.heading)) violated("non-finite heading " + std::to_string(c.heading), v, method);
  if (!std::isfinite(c.speed)) violated("non-finite speed " + std::to_string(c.speed), v, method);
  if (!std::isfinite(c.alpha_attraction)) violated("non-finite alpha_A", v, method);
  if (c.alpha_attraction < 0.0 || c.alpha_attraction > 1.0) {
    violated("alpha_A " + std::to_string(c.alpha_attraction) + " outside [0, 1]", v, method);
  }
  if (c.robot_id != v.robot_id) violated("command for robot " + std::to_string(c.robot_id), v, method);
  if (c.step != v.step) violated("command for step " + std::to_string(c.step), v, method);
  const agent::DebugSnapshot map = controller.debug();
  for (double x : map.activity) {
    if (!(x >= -p.binn.D && x <= p.binn.B)) {
      violated("activity " + std::to_string(x) + " outside [-D, B] = [" + std::to_string(-p.binn.D) + ", " +
                   std::to_string(p.binn.B) + "]",
               v, method);
    }
  }
}

}  // namespace

int controller_target(const std::uint8_t* data, std::size_t size) {
  ByteReader in(std::span<const std::uint8_t>(data, size));
  const agent::AgentParams params;  // the defaults (validated parameters only)
  const int method = static_cast<int>(in.integer(0, 4));
  const std::unique_ptr<agent::Controller> controller =
      agent::make_controller(static_cast<agent::Method>(method), params);
  SensorView view;
  view.robot_id = static_cast<std::uint32_t>(in.integer(1, 20));
  view.arena = Arena{in.number(5.0, 150.0), in.number(5.0, 150.0)};
  view.dt_s = in.number(0.01, 1.0);
  const int views = static_cast<int>(in.integer(1, kMaxViews));
  for (int k = 0; k < views; ++k) {
    view = next_view(in, view, params.sensing_range, k == 0);
    const Command c = controller->step(view);
    check(c, view, *controller, params, method);
  }
  return 0;
}

}  // namespace shoal::fuzz
