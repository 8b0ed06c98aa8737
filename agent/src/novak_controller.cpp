#include "shoal/agent/novak_controller.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "shoal/agent/hierarchy.hpp"
#include "shoal/agent/params_io.hpp"

namespace shoal::agent {
namespace {

bool finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

// The escape term of one repulsive influence at distance d (surface distance
// for obstacles): full at contact, fading linearly to zero at `range`.
Eigen::Vector2d repulsion(const Eigen::Vector2d& self, const Eigen::Vector2d& centre, double d,
                          double range) {
  const double weight = std::max(0.0, 1.0 - std::max(d, 0.0) / range);
  if (weight == 0.0) return Eigen::Vector2d::Zero();
  Eigen::Vector2d away = self - centre;
  const double n = away.norm();
  if (n < 1e-12) return Eigen::Vector2d::Zero();  // on top of it: no direction to flee
  return weight * away / n;
}

Eigen::Vector2d nearest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

}  // namespace

NovakController::NovakController(const NovakParams& params, double max_speed, double desired_distance)
    : p_(params), max_speed_(max_speed), separation_radius_(desired_distance), motion_(params.track_timeout_s) {
  p_.validate("novak controller");
  if (!(max_speed > 0.0) || !std::isfinite(max_speed)) {
    throw ParamsError("novak controller: max_speed must be > 0 (got " + std::to_string(max_speed) + ")");
  }
  if (!(desired_distance > 0.0) || !std::isfinite(desired_distance)) {
    throw ParamsError("novak controller: desired_distance must be > 0 (got " + std::to_string(desired_distance) + ")");
  }
}

Command NovakController::step(const SensorView& view) {
  Command cmd;
  cmd.robot_id = view.robot_id;
  cmd.step = view.step;
  cmd.alpha_attraction = 0.5;  // no attraction/repulsion ratio in this model

  const bool self_ok = finite(view.self.x, view.self.y);
  const double own_heading = std::isfinite(view.self.heading) ? view.self.heading : 0.0;
  std::vector<SensedRobot> robots;
  robots.reserve(view.robots.size());
  for (const auto& r : view.robots) {
    if (finite(r.x, r.y) && r.id != view.robot_id) robots.push_back(r);
  }
  motion_.observe(robots, view.time_s);

  bool active = false;
  for (const auto& t : view.threats) active = active || finite(t.x, t.y);
  bool sees_escape = false;
  for (const auto& r : robots) sees_escape = sees_escape || r.mode == Mode::Escape;
  const Mode mode = active ? Mode::Escape : (sees_escape ? Mode::Follow : Mode::Align);
  hierarchy_ = hierarchy_index(mode, robots, hierarchy_);
  cmd.mode = mode;
  cmd.hierarchy = hierarchy_;

  const double dt = view.dt_s;
  if (!self_ok || !(dt > 0.0) || !std::isfinite(dt)) {
    // Nothing sensible to integrate: stand still, keep the state.
    cmd.heading = own_heading;
    cmd.speed = 0.0;
    return cmd;
  }

  const Eigen::Vector2d self(view.self.x, view.self.y);
  Eigen::Vector2d accel = Eigen::Vector2d::Zero();

  if (!robots.empty()) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    Eigen::Vector2d separation = Eigen::Vector2d::Zero();
    Eigen::Vector2d mean_velocity = Eigen::Vector2d::Zero();
    int aligned = 0;
    const bool escaping_only = mode == Mode::Follow && p_.passive_aligns_with_escaping_only;
    for (const auto& r : robots) {
      const Eigen::Vector2d q(r.x, r.y);
      centroid += q;
      const Eigen::Vector2d away = self - q;
      const double d = away.norm();
      if (d > 1e-9 && d < separation_radius_) separation += away / (d * d);
      if (escaping_only && r.mode != Mode::Escape) continue;
      if (auto v = motion_.velocity(r.id)) {
        mean_velocity += *v;
        ++aligned;
      }
    }
    centroid /= static_cast<double>(robots.size());
    accel += p_.cohesion_gain * (centroid - self);
    accel += p_.separation_gain * separation;
    if (aligned > 0) accel += p_.alignment_gain * (mean_velocity / aligned - velocity_);
  }

  Eigen::Vector2d escape = Eigen::Vector2d::Zero();
  for (const auto& t : view.threats) {
    if (!finite(t.x, t.y)) continue;
    const Eigen::Vector2d q(t.x, t.y);
    escape += repulsion(self, q, (self - q).norm(), p_.repulsion_range);
  }
  // one influence per sensed piece of obstacle boundary, from its nearest point
  for (std::size_t i = 0; i < view.obstacles.size();) {
    const std::uint32_t piece = view.obstacles[i].piece;
    std::optional<Eigen::Vector2d> nearest;
    for (; i < view.obstacles.size() && view.obstacles[i].piece == piece; ++i) {
      const auto& o = view.obstacles[i];
      if (!finite(o.x0, o.y0) || !finite(o.x1, o.y1)) continue;
      const Eigen::Vector2d q = nearest_on_segment({o.x0, o.y0}, {o.x1, o.y1}, self);
      if (!nearest || (q - self).squaredNorm() < (*nearest - self).squaredNorm()) nearest = q;
    }
    if (nearest) escape += repulsion(self, *nearest, (self - *nearest).norm(), p_.repulsion_range);
  }
  accel += p_.repulsion_gain * escape;

  Eigen::Vector2d v = velocity_ + dt * accel;
  if (!v.allFinite()) v = Eigen::Vector2d::Zero();
  const double speed = v.norm();
  if (speed > max_speed_) v *= max_speed_ / speed;
  velocity_ = v;

  cmd.speed = std::min(velocity_.norm(), max_speed_);  // the rescale above can land one ulp over
  cmd.heading = cmd.speed > 1e-12 ? std::atan2(velocity_.y(), velocity_.x()) : own_heading;
  return cmd;
}

}  // namespace shoal::agent
