#pragma once
// Builds a SensorView step by step for controller tests:
//   SensorViewBuilder().step(3).at(10.5, 10.5).robot(2, 12.5, 10.5, Mode::Escape, 1).build()

#include <cmath>
#include <cstdint>
#include <numbers>

#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent::test {

/// A whole circle sensed as one piece: `chords` chords with their ends on the circle.
inline void add_sensed_circle(SensorView& v, double x, double y, double r, int chords = 32) {
  const std::uint32_t piece = v.obstacles.empty() ? 0 : v.obstacles.back().piece + 1;
  const double step = 2.0 * std::numbers::pi / chords;
  for (int k = 0; k < chords; ++k) {
    v.obstacles.push_back(SensedObstacle{x + r * std::cos(k * step), y + r * std::sin(k * step),
                                         x + r * std::cos((k + 1) * step), y + r * std::sin((k + 1) * step), piece});
  }
}

/// One sensed segment, a piece of its own.
inline void add_sensed_segment(SensorView& v, double x0, double y0, double x1, double y1) {
  const std::uint32_t piece = v.obstacles.empty() ? 0 : v.obstacles.back().piece + 1;
  v.obstacles.push_back(SensedObstacle{x0, y0, x1, y1, piece});
}

class SensorViewBuilder {
 public:
  SensorViewBuilder() {
    view_.robot_id = 1;
    view_.dt_s = 0.1;
    view_.arena = Arena{70.0, 70.0};
  }
  SensorViewBuilder& id(std::uint32_t robot_id) {
    view_.robot_id = robot_id;
    return *this;
  }
  SensorViewBuilder& step(std::int64_t k) {
    view_.step = k;
    view_.time_s = static_cast<double>(k) * view_.dt_s;
    return *this;
  }
  SensorViewBuilder& arena(double width, double height) {
    view_.arena = Arena{width, height};
    return *this;
  }
  SensorViewBuilder& at(double x, double y, double heading = 0.0) {
    view_.self = Pose{x, y, heading};
    return *this;
  }
  SensorViewBuilder& robot(std::uint32_t rid, double x, double y, Mode mode = Mode::Align,
                           std::int32_t hierarchy = kNoHierarchy) {
    view_.robots.push_back(SensedRobot{rid, x, y, mode, hierarchy});
    return *this;
  }
  SensorViewBuilder& obstacle(double x, double y, double radius) {
    add_sensed_circle(view_, x, y, radius);
    return *this;
  }
  SensorViewBuilder& threat(double x, double y) {
    view_.threats.push_back(SensedThreat{x, y});
    return *this;
  }
  SensorView build() const { return view_; }

 private:
  SensorView view_;
};

}  // namespace shoal::agent::test
