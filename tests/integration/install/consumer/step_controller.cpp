// Steps shoal's controller on one hand-made SensorView: a robot at (10, 10)
// with a threat 3 m east of it. Exit 0 when the command is sane (it answers
// this robot and step, escapes, moves no faster than V_max, westwards).
#include <cmath>
#include <cstdio>

#include "shoal/agent/controller.hpp"

int main() {
  using namespace shoal;
  const agent::AgentParams params = agent::default_params(agent::Method::Shoal);
  auto controller = agent::make_controller(agent::Method::Shoal, params);

  SensorView view;
  view.robot_id = 7;
  view.step = 0;
  view.dt_s = 0.1;
  view.arena = {20.0, 20.0};
  view.self = {10.0, 10.0, 0.0};
  view.threats.push_back({13.0, 10.0});

  Command cmd;
  for (int k = 0; k < 5; ++k) {
    view.step = k;
    view.time_s = k * view.dt_s;
    cmd = controller->step(view);
  }
  std::printf("robot %u step %lld: mode %s, heading %.3f rad, speed %.3f m/s\n", cmd.robot_id,
              static_cast<long long>(cmd.step), std::string(to_string(cmd.mode)).c_str(), cmd.heading, cmd.speed);
  int bad = 0;
  auto check = [&bad](bool ok, const char* what) {
    if (!ok) {
      std::fprintf(stderr, "not sane: %s\n", what);
      ++bad;
    }
  };
  check(cmd.robot_id == view.robot_id, "the command answers another robot");
  check(cmd.step == view.step, "the command does not echo the view's step");
  check(cmd.mode == Mode::Escape, "a robot 3 m from a threat is not in Escape mode");
  check(std::isfinite(cmd.heading) && std::isfinite(cmd.speed), "heading or speed not finite");
  check(cmd.speed > 0.0 && cmd.speed <= params.max_speed, "speed not in (0, V_max]");
  check(std::cos(cmd.heading) < 0.0, "the robot does not move away (west) from a threat east of it");
  return bad == 0 ? 0 : 1;
}
