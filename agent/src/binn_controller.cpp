#include "shoal/agent/binn_controller.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shoal/agent/hierarchy.hpp"
#include "shoal/agent/map_inputs.hpp"
#include "shoal/agent/mode_machine.hpp"
#include "shoal/agent/speed_law.hpp"

namespace shoal::agent {
namespace {

ShuntingParams shunting_params(const BinnParams& b) {
  return ShuntingParams{b.A, b.B, b.D, b.mu, b.beta, b.sigma, b.cell_size, b.r0, b.float_local_maps};
}

double distance(const SensedRobot& r, const Pose& p) { return std::hypot(r.x - p.x, r.y - p.y); }

/// C * (P - P_c)/|P - P_c|, the form of eq. (12), (15), (16).
Eigen::Vector2d towards(const NeuralMap& map, std::optional<Cell> command, const Pose& self, double gain) {
  if (!command) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d d = map.position(*command) - Eigen::Vector2d(self.x, self.y);
  const double n = d.norm();
  if (n <= 1e-12) return Eigen::Vector2d::Zero();
  return gain * d / n;
}

/// The outermost ring of cells of a map covering the arena: the walls.
void stamp_border(NeuralMap& map, double value) {
  auto& g = map.grid();
  for (int ix = 0; ix < g.width(); ++ix) {
    g.set_input(ix, 0, value);
    g.set_input(ix, g.height() - 1, value);
  }
  for (int iy = 0; iy < g.height(); ++iy) {
    g.set_input(0, iy, value);
    g.set_input(g.width() - 1, iy, value);
  }
}

}  // namespace

double average_neighbour_distance(std::vector<double> distances, int k) {
  if (distances.empty()) return 0.0;
  std::size_t n = distances.size();
  if (k > 0 && static_cast<std::size_t>(k) < n) {
    n = static_cast<std::size_t>(k);
    std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(n - 1), distances.end());
    std::sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(n));
  } else {
    std::sort(distances.begin(), distances.end());
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += distances[i];  // ascending: the same sum however they arrived
  return sum / static_cast<double>(n);
}

BinnController::BinnController(const AgentParams& params, RatioRule rule)
    : params_(params),
      shunting_(shunting_params(params.binn)),
      rule_(rule),
      command_rules_{params.rules.skip_obstacle_cells, params.rules.inhibited_fallback},
      alpha_A_(rule == RatioRule::Fixed ? params.adaptive.fixed_alpha_A : params.adaptive.initial_alpha_A),
      modes_(params.sensing_range, params.threat_memory_merge, params.rules.new_threat_in_range_only),
      follower_(params.rules, params.forces.desired_distance, params.binn.cell_size, params.sensing_range) {}

double BinnController::body_reach() const {
  return params_.rules.repulsion_bodies ? params_.forces.robot_obstacle_distance : -1.0;
}

double BinnController::escape_distance() const {
  double d = params_.forces.safe_distance;
  // (seen_ids_ counts the others; the swarm it has seen includes itself)
  const int swarm = static_cast<int>(seen_ids_.size()) + 1;
  if (params_.rules.escape_distance_grows && swarm > params_.forces.escape_distance_swarm) {
    d += params_.forces.escape_distance_per_robot * static_cast<double>(swarm - params_.forces.escape_distance_swarm);
  }
  return d;
}

Command BinnController::step(const SensorView& view) {
  if (!have_heading_) {
    heading_ = view.self.heading;
    have_heading_ = true;
  }
  motion_.observe(view.robots, view.time_s);
  for (const auto& r : view.robots) seen_ids_.insert(r.id);

  const ModeInputs in = modes_.observe(view);
  const Mode mode_before = mode_;
  mode_ = next_mode(mode_, in, params_.rules.handoff_needs_no_threat);
  if (mode_before == Mode::Align && mode_ == Mode::Follow) flight_origin_ = SensedThreat{view.self.x, view.self.y};
  if (mode_ == Mode::Escape && mode_before != Mode::Escape) {
    escape_step_ = view.step;
    escape_course_.reset();
    if (mode_before == Mode::Follow && towards_followed_) {
      escape_course_ = Course{Eigen::Vector2d(view.self.x, view.self.y), *towards_followed_};
    }
  }
  if (params_.rules.newest_escape_leads && mode_before == Mode::Escape) {
    // The newest alarm leads: the hand-off it did not see happen, and none
    // to robots that turned at the same step with a higher id (else they all
    // hand over to each other at once). Of two that cannot tell which turned
    // later, the one still fleeing leads and the one at rest on its safe
    // ground hands over; both moving or both at rest: the lower id.
    const auto yields_to = [&](std::uint32_t id) {
      const auto v = motion_.velocity(id);
      const bool own_moving = last_speed_ > kMovingSpeed;
      if (v && (v->norm() > kMovingSpeed) != own_moving) return !own_moving;
      return id < view.robot_id;
    };
    mode_ = modes_.sees_newer_escape(escape_step_, view.robot_id, yields_to) ? Mode::Follow : Mode::Escape;
  }
  const std::int32_t index_before = hierarchy_;
  hierarchy_ = hierarchy_index(mode_, view.robots, hierarchy_);
  if (mode_ == Mode::Follow) {
    hierarchy_ = follower_.update_search(view, index_before, hierarchy_);
  } else {
    follower_.forget();
  }
  if (mode_ != Mode::Escape) trail_.reset();  // a later Escape spell starts afresh

  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  steering_ = Steering::None;
  switch (mode_) {
    case Mode::Escape: force = escape_force(view); break;
    case Mode::Follow: force = follow_force(view); break;
    case Mode::Align:
      if (params_.align == AlignBehaviour::Separate) force = separation_force(view);
      break;
  }

  const double magnitude = force.norm();
  if (magnitude > 0.0) heading_ = std::atan2(force.y(), force.x());
  Command c;
  c.robot_id = view.robot_id;
  c.step = view.step;
  c.heading = heading_;
  c.speed = speed_from_force(magnitude, params_.max_speed);
  last_speed_ = c.speed;
  c.mode = mode_;
  c.hierarchy = hierarchy_;
  c.alpha_attraction = alpha_A_;
  return c;
}

Eigen::Vector2d BinnController::escape_force(const SensorView& view) {
  if (!arena_map_) arena_map_ = NeuralMap::covering(view.arena, shunting_);
  steering_ = Steering::Arena;
  NeuralMap& map = *arena_map_;
  if (params_.rules.escape_to_safe_ground) return safe_ground_force(view, map);
  const double E = params_.binn.E;
  map.grid().clear_input();
  for (const auto& t : modes_.memory().threats()) map.set_point_input(t.x, t.y, E);  // eq. (13)
  stamp_obstacles(map, view, -E);
  stamp_robot_bodies(map, view, params_.forces.robot_obstacle_distance, -E);
  map.grid().integrate(params_.binn.dt, params_.binn.iterations);

  const double d = modes_.memory().nearest_distance(view.self.x, view.self.y);
  if (!(d > 0.0 && d <= escape_distance())) return Eigen::Vector2d::Zero();  // eq. (16)
  const auto here = map.cell_at(view.self.x, view.self.y);
  if (!here) return Eigen::Vector2d::Zero();
  const auto came_from = trail_.step(*here);
  const auto avoid = params_.rules.escape_no_return ? came_from : std::nullopt;
  return towards(map, repulsion_command(map.grid(), *here, avoid, command_rules_), view.self, params_.forces.C_R);
}

Eigen::Vector2d BinnController::safe_ground_force(const SensorView& view, NeuralMap& map) {
  // Yang and Meng's navigation on the arena map: safe ground is the target
  // (+E), obstacles, walls, other robots' bodies and the threats themselves
  // are -E, and the robot climbs the landscape, which has no local maxima
  // away from the targets, around whatever it senses in the way.
  const double E = params_.binn.E;
  const auto& f = params_.forces;
  auto& g = map.grid();
  g.clear_input();
  std::vector<SensedThreat> dangers = modes_.memory().threats();
  if (params_.rules.flee_flight_origin && flight_origin_) dangers.push_back(*flight_origin_);
  if (params_.rules.flee_alarm_places) {
    dangers.insert(dangers.end(), modes_.alarm_places().begin(), modes_.alarm_places().end());
  }
  safe_.update(map, view.arena, dangers,
               SafeGroundParams{escape_distance(), f.safe_ground_wall_margin, f.safe_ground_reach_fraction});
  // (rules.escape_towards_leader: only the safe ground on its course, if any)
  course_cells_.clear();
  if (params_.rules.escape_towards_leader && escape_course_) {
    for (const Cell& c : safe_.cells()) {
      if (on_course(map, c)) course_cells_.push_back(c);
    }
  }
  for (const Cell& c : course_cells_.empty() ? safe_.cells() : course_cells_) g.set_input(c.ix, c.iy, E);
  stamp_border(map, -E);
  for (const auto& t : modes_.memory().threats()) map.set_point_input(t.x, t.y, -E);
  stamp_obstacles(map, view, -E);
  stamp_robot_bodies(map, view, f.robot_obstacle_distance, -E);
  if (!arena_settled_) {  // a new map: let the targets' activity reach across it first
    g.integrate(params_.binn.dt, f.safe_ground_settle_iterations);
    arena_settled_ = true;
  }
  g.integrate(params_.binn.dt, params_.binn.iterations);

  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  if (params_.rules.escape_keeps_distance) {
    int close = 0;
    force += f.escape_repulsion_weight * neighbour_repulsion(view, close);
  }
  if (safe_.contains(view.self.x, view.self.y)) return force;  // arrived: eq. (16)'s d > d_s
  const auto here = map.cell_at(view.self.x, view.self.y);
  if (!here) return force;
  trail_.step(*here);
  return force + towards(map, attraction_command(g, *here, command_rules_), view.self, f.C_R);
}

bool BinnController::on_course(const NeuralMap& map, Cell c) const {
  const Eigen::Vector2d d = map.position(c) - escape_course_->from;
  const double n = d.norm();
  if (n <= 1e-12) return true;
  constexpr double kPi = 3.14159265358979323846;
  return d.dot(escape_course_->direction) >= n * std::cos(params_.forces.escape_course_half_angle * kPi / 180.0);
}

Eigen::Vector2d BinnController::neighbour_repulsion(const SensorView& view, int& close) {
  prepare_local_maps(view);
  NeuralMap& rep = *repulsion_map_;
  const double E = params_.binn.E, Rd = params_.forces.desired_distance;
  // Escape robots only: followers keep their own distance, and a leader
  // that also gives way to them is held in place by its own swarm
  close = stamp_close_robots(rep, view, Rd, E, body_reach(), Mode::Escape);
  if (close == 0) return Eigen::Vector2d::Zero();
  for (const auto& t : view.threats) rep.set_point_input(t.x, t.y, E);
  stamp_obstacles(rep, view, -E);
  rep.grid().integrate(params_.binn.dt, params_.binn.iterations);
  const auto here = rep.cell_at(view.self.x, view.self.y);
  if (!here) return Eigen::Vector2d::Zero();
  return close * towards(rep, repulsion_command(rep.grid(), *here, std::nullopt, command_rules_), view.self,
                         params_.forces.C_R);
}

void BinnController::prepare_local_maps(const SensorView& view) {
  for (auto* m : {&attraction_map_, &repulsion_map_}) {
    if (!*m) {
      *m = NeuralMap::centred(params_.binn.local_size, view.self.x, view.self.y, shunting_);
    } else {
      (*m)->recentre(view.self.x, view.self.y);
    }
    (*m)->grid().clear_input();
    (*m)->set_outside_input(view.arena, -params_.binn.E);  // the arena wall is an obstacle
  }
}

double BinnController::obstacle_inhibition(const SensorView& view, const NeuralMap& attraction, Cell here) {
  if (!params_.rules.inhibition_without_bodies) return neighbour_negative_activity(attraction.grid(), here);
  if (!inhibition_map_) {
    inhibition_map_ = NeuralMap::centred(params_.binn.local_size, view.self.x, view.self.y, shunting_);
  } else {
    inhibition_map_->recentre(view.self.x, view.self.y);
  }
  NeuralMap& m = *inhibition_map_;
  m.grid().clear_input();
  m.set_outside_input(view.arena, -params_.binn.E);
  stamp_obstacles(m, view, -params_.binn.E);
  m.grid().integrate(params_.binn.dt, params_.binn.iterations);
  return neighbour_negative_activity(m.grid(), here);
}

Eigen::Vector2d BinnController::follow_force(const SensorView& view) {
  prepare_local_maps(view);
  steering_ = Steering::Local;
  NeuralMap& att = *attraction_map_;
  NeuralMap& rep = *repulsion_map_;
  const double E = params_.binn.E, Rd = params_.forces.desired_distance;
  const auto& rules = params_.rules;

  // Whom it follows (eq. 10), or the place it remembers instead (FollowerMemory).
  std::vector<SensedRobot> targets = attraction_targets(view.robots, hierarchy_, view.self.x, view.self.y);
  const std::optional<Eigen::Vector2d> place = follower_.place_to_head_for(view, targets, motion_);
  if (!targets.empty()) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& t : targets) mean += Eigen::Vector2d(t.x - view.self.x, t.y - view.self.y);
    if (mean.norm() > 1e-9) towards_followed_ = mean.normalized();
  }

  // Stamp the inputs.
  stamp_robot_bodies(att, view, params_.forces.robot_obstacle_distance, -E, targets);
  for (const auto& t : targets) att.set_point_input(t.x, t.y, E);  // eq. (10)
  if (place) set_point_or_towards(att, view.self, place->x(), place->y(), E);
  std::vector<double> distances;
  distances.reserve(view.robots.size());
  for (const auto& r : view.robots) distances.push_back(distance(r, view.self));
  // eq. (13), except that with rules.repulsion_bodies a robot nearer than
  // robot_obstacle_distance is a body in the way (-E) here too: +E gives a
  // gradient only a cell or two wide, so in a crowd two robots driven by
  // repulsion alone closed in
  const int close = stamp_close_robots(rep, view, Rd, E, body_reach());
  for (const auto& t : view.threats) rep.set_point_input(t.x, t.y, E);
  stamp_obstacles(att, view, -E);
  stamp_obstacles(rep, view, -E);

  // Integrate.
  att.grid().integrate(params_.binn.dt, params_.binn.iterations);
  rep.grid().integrate(params_.binn.dt, params_.binn.iterations);
  const auto here = att.cell_at(view.self.x, view.self.y);  // the centre cell of both maps
  if (!here) return Eigen::Vector2d::Zero();

  // Adapt the ratio (Algorithm 1 needs neighbours to average over).
  if (!distances.empty()) {
    const RatioInputs ratio{average_neighbour_distance(distances, params_.adaptive.average_over),
                            obstacle_inhibition(view, att, *here)};
    alpha_A_ = next_alpha_attraction(rule_, alpha_A_, ratio, Rd, params_.adaptive.stride,
                                     params_.adaptive.fixed_alpha_A);
  }

  // Sum the forces, eq. (24): every term of a sum shares its map's command neuron.
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  const int lower = place ? 1 : lower_index_count(view.robots, hierarchy_);
  if (lower > 0 && (!targets.empty() || place)) {
    // (full_memory_pull: alpha_A falls while a follower is within R_d, which
    // would leave a searching robot pushed along by its own followers)
    const double weight = place && rules.full_memory_pull ? 1.0 : alpha_A_;
    force += weight * lower *
             towards(att, attraction_command(att.grid(), *here, command_rules_), view.self, params_.forces.C_A);
  }
  if (close > 0) {
    force += (1.0 - alpha_A_) * close *
             towards(rep, repulsion_command(rep.grid(), *here, std::nullopt, command_rules_), view.self,
                     params_.forces.C_R);
  }
  return force;
}

Eigen::Vector2d BinnController::separation_force(const SensorView& view) {
  prepare_local_maps(view);
  NeuralMap& rep = *repulsion_map_;
  const int close = stamp_close_robots(rep, view, params_.forces.desired_distance, params_.binn.E, -1.0);
  stamp_obstacles(rep, view, -params_.binn.E);
  rep.grid().integrate(params_.binn.dt, params_.binn.iterations);
  const auto here = rep.cell_at(view.self.x, view.self.y);
  if (close == 0 || !here) return Eigen::Vector2d::Zero();
  return (1.0 - alpha_A_) * close *
         towards(rep, repulsion_command(rep.grid(), *here, std::nullopt, command_rules_), view.self,
                 params_.forces.C_R);
}

DebugSnapshot BinnController::debug() const {
  const NeuralMap* map = nullptr;
  if (steering_ == Steering::Arena && arena_map_) map = &*arena_map_;
  if (steering_ == Steering::Local && attraction_map_) map = &*attraction_map_;
  DebugSnapshot s;
  s.alpha_attraction = alpha_A_;
  if (map == nullptr) return s;
  const auto& g = map->grid();
  s.width = g.width();
  s.height = g.height();
  s.cell_size = map->cell_size();
  const Eigen::Vector2d centre = map->position(Cell{0, 0});
  s.origin_x = centre.x();
  s.origin_y = centre.y();
  s.activity.resize(static_cast<std::size_t>(s.width) * s.height);
  for (int iy = 0; iy < s.height; ++iy)
    for (int ix = 0; ix < s.width; ++ix) s.activity[static_cast<std::size_t>(iy) * s.width + ix] = g.activity(ix, iy);
  return s;
}

}  // namespace shoal::agent
