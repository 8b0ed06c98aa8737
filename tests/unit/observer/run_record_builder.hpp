#pragma once
// Builds a RunRecord by hand for metric tests:
//   RunRecordBuilder().robots({1, 2}).threat(0, 0)
//       .state(false).robot(1, 3, 4).robot(2, 5, 4).done() ...

#include <cstdint>
#include <vector>

#include "shoal/observer/run_record.hpp"

namespace shoal::observer::test {

class RunRecordBuilder {
 public:
  RunRecordBuilder() {
    run_.info.scenario_name = "hand-built";
    run_.info.seed = 11;
    run_.info.arena = Arena{100.0, 100.0};
    run_.info.dt_s = 0.1;
    run_.info.t_max_s = 100.0;
    run_.info.danger_radius = 40.0;
    run_.info.sensing_range = 8.0;
    run_.info.robot_radius = 0.2;
    run_.info.max_speed = 1.4;
    run_.info.method = "proposed";
    run_.info.params_sha256 = "abc123";
  }
  RunRecordBuilder& robots(std::vector<std::uint32_t> ids) {
    run_.info.robot_ids = std::move(ids);
    return *this;
  }
  RunRecordBuilder& threat(double x, double y, double at = 0.0) {
    run_.info.threats.push_back(ThreatInfo{x, y, at});
    return *this;
  }
  RunRecordBuilder& obstacle(double x, double y, double r, double vx = 0.0, double vy = 0.0) {
    run_.info.obstacles.push_back(ObstacleInfo{x, y, r, vx, vy, false});
    return *this;
  }
  /// Starts the next step (time = step * dt).
  RunRecordBuilder& state(bool escaped) {
    WorldState s;
    s.step = static_cast<std::int64_t>(run_.states.size());
    s.time_s = static_cast<double>(s.step) * run_.info.dt_s;
    s.escaped = escaped;
    run_.states.push_back(s);
    return *this;
  }
  RunRecordBuilder& robot(std::uint32_t id, double x, double y, double speed = 0.0, Mode mode = Mode::Follow,
                          RobotStatus status = RobotStatus::Active) {
    RobotState r;
    r.id = id;
    r.x = x;
    r.y = y;
    r.speed = speed;
    r.mode = mode;
    r.status = status;
    run_.states.back().robots.push_back(r);
    return *this;
  }
  RunRecordBuilder& event(EventKind kind, std::uint32_t robot_id, std::int64_t other = 0) {
    run_.states.back().events.push_back(WorldEvent{kind, robot_id, other, ""});
    return *this;
  }
  /// Any obstacle (a polygon, a wall).
  RunRecordBuilder& obstacle(ObstacleInfo o) {
    run_.info.obstacles.push_back(std::move(o));
    return *this;
  }
  RunRecordBuilder& moving_obstacle(std::uint32_t index, double x, double y) {
    run_.states.back().moving_obstacles.push_back(ObstaclePosition{index, x, y});
    return *this;
  }
  RunRecord build() const { return run_; }

 private:
  RunRecord run_;
};

}  // namespace shoal::observer::test
