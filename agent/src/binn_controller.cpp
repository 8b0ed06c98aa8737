#include "shoal/agent/binn_controller.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shoal/agent/command_neuron.hpp"
#include "shoal/agent/hierarchy.hpp"
#include "shoal/agent/mode_machine.hpp"

namespace shoal::agent {
namespace {

ShuntingParams shunting_params(const BinnParams& b) {
  return ShuntingParams{b.A, b.B, b.D, b.mu, b.beta, b.sigma, b.cell_size, b.r0};
}

// Slower than this a sighted robot is standing (sensing noise, jitter) [m/s].
constexpr double kMovingSpeed = 0.1;

double distance(const SensedRobot& r, const Pose& p) { return std::hypot(r.x - p.x, r.y - p.y); }

/// C * (P - P_c)/|P - P_c|, the form of eq. (12), (15), (16).
Eigen::Vector2d towards(const NeuralMap& map, std::optional<Cell> command, const Pose& self, double gain) {
  if (!command) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d d = map.position(*command) - Eigen::Vector2d(self.x, self.y);
  const double n = d.norm();
  if (n <= 1e-12) return Eigen::Vector2d::Zero();
  return gain * d / n;
}

/// Sets I at (x, y), or, when it lies beyond the map, at the map cell on the
/// way to it from the robot: a place the robot remembers is still a direction.
void set_point_or_towards(NeuralMap& map, const Pose& self, double x, double y, double value) {
  if (map.cell_at(x, y)) {
    map.set_point_input(x, y, value);
    return;
  }
  const Eigen::Vector2d from(self.x, self.y), to(x, y);
  const Eigen::Vector2d lo = map.position(Cell{0, 0});
  const Eigen::Vector2d hi = map.position(Cell{map.grid().width() - 1, map.grid().height() - 1});
  double t = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double d = to[k] - from[k];
    if (d > 0.0 && to[k] > hi[k]) t = std::min(t, (hi[k] - from[k]) / d);
    if (d < 0.0 && to[k] < lo[k]) t = std::min(t, (lo[k] - from[k]) / d);
  }
  const Eigen::Vector2d p = from + std::max(t, 0.0) * (to - from);
  if (map.cell_at(p.x(), p.y())) {
    map.set_point_input(p.x(), p.y(), value);
  } else {  // rounding at the border: the nearest neuron inside
    const Eigen::Vector2d q = p.cwiseMax(lo).cwiseMin(hi);
    map.set_point_input(q.x(), q.y(), value);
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
      alpha_A_(rule == RatioRule::Fixed ? params.adaptive.fixed_alpha_A : params.adaptive.initial_alpha_A),
      memory_(params.threat_memory_merge),
      appearance_(params.sensing_range, params.threat_memory_merge) {}

Command BinnController::step(const SensorView& view) {
  if (!have_heading_) {
    heading_ = view.self.heading;
    have_heading_ = true;
  }

  motion_.observe(view.robots, view.time_s);
  ModeInputs in;
  in.senses_threat = !view.threats.empty();
  memory_.observe(view.threats);
  in.senses_new_threat = appearance_.observe(view.self, view.threats);
  std::map<std::uint32_t, Mode> seen_modes;
  for (const auto& r : view.robots) {
    in.sees_escape = in.sees_escape || r.mode == Mode::Escape;
    in.sees_follow = in.sees_follow || r.mode == Mode::Follow;
    const auto before = last_seen_modes_.find(r.id);
    if (before != last_seen_modes_.end() && before->second == Mode::Follow && r.mode == Mode::Escape) {
      in.sees_new_escape = true;
    }
    seen_modes.emplace(r.id, r.mode);
  }
  last_seen_modes_ = std::move(seen_modes);

  mode_ = next_mode(mode_, in);
  const std::int32_t index_before = hierarchy_;
  hierarchy_ = hierarchy_index(mode_, view.robots, hierarchy_);
  if (params_.remember_target && params_.search_when_cut_off && mode_ == Mode::Follow) {
    update_search(view, index_before);
  } else {
    searching_ = false;
    // a memory from before an Escape spell is no place to search later
    if (params_.search_when_cut_off && mode_ != Mode::Follow) last_target_.reset();
  }

  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  steering_ = Steering::None;
  if (mode_ != Mode::Escape) {  // a later Escape spell starts afresh
    escape_cell_.reset();
    escape_came_from_.reset();
  }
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
  c.mode = mode_;
  c.hierarchy = hierarchy_;
  c.alpha_attraction = alpha_A_;
  return c;
}

void BinnController::stamp_obstacles(NeuralMap& map, const SensorView& view) const {
  for (const auto& o : view.obstacles) map.set_segment_input(o.x0, o.y0, o.x1, o.y1, -params_.binn.E);
}

void BinnController::stamp_robot_obstacles(NeuralMap& map, const SensorView& view,
                                           const std::vector<SensedRobot>* except) const {
  const double reach = params_.forces.robot_obstacle_distance;
  for (const auto& r : view.robots) {
    const double d = distance(r, view.self);
    if (!(d > 0.0 && d <= reach)) continue;
    if (except != nullptr &&
        std::any_of(except->begin(), except->end(), [&](const SensedRobot& t) { return t.id == r.id; })) {
      continue;
    }
    map.set_point_input(r.x, r.y, -params_.binn.E);
  }
}

Eigen::Vector2d BinnController::escape_force(const SensorView& view) {
  if (!arena_map_) arena_map_ = NeuralMap::covering(view.arena, shunting_);
  steering_ = Steering::Arena;
  NeuralMap& map = *arena_map_;
  map.grid().clear_input();
  for (const auto& t : memory_.threats()) map.set_point_input(t.x, t.y, params_.binn.E);  // eq. (13)
  stamp_obstacles(map, view);
  stamp_robot_obstacles(map, view, nullptr);
  map.grid().integrate(params_.binn.dt, params_.binn.iterations);

  const double d = memory_.nearest_distance(view.self.x, view.self.y);
  if (!(d > 0.0 && d <= params_.forces.safe_distance)) return Eigen::Vector2d::Zero();  // eq. (16)
  const auto here = map.cell_at(view.self.x, view.self.y);
  if (!here) return Eigen::Vector2d::Zero();
  if (escape_cell_ && !(*escape_cell_ == *here)) escape_came_from_ = escape_cell_;
  escape_cell_ = here;
  const auto came_from = params_.escape_no_return ? escape_came_from_ : std::nullopt;
  return towards(map, repulsion_command(map.grid(), *here, came_from), view.self, params_.forces.C_R);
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

void BinnController::update_search(const SensorView& view, std::int32_t index_before) {
  const bool memory_ahead =
      last_target_ && (*last_target_ - Eigen::Vector2d(view.self.x, view.self.y)).norm() > params_.forces.desired_distance;
  if (!memory_ahead || index_before < 1) {
    searching_ = false;
    return;
  }
  if (searching_ && lower_index_count(view.robots, search_index_) > 0) {
    searching_ = false;  // sees a robot as near the Escape robot as the one it lost
  } else if (hierarchy_ > index_before) {
    // No robot with an index lower than its own is in sight any more: it lost
    // whom it followed. Peers of its index may still be in sight, but they are
    // no nearer the Escape robot than it is; its own memory is a direction.
    if (!searching_) search_index_ = index_before;
    searching_ = true;
    // Only robots with a higher index in sight (a rise by two or more): they
    // got their index from it or from each other, so they are no reason to
    // count up. It keeps its index, so its own followers keep following it.
    if (hierarchy_ > index_before + 1) hierarchy_ = index_before;
  }
}

Eigen::Vector2d BinnController::follow_force(const SensorView& view) {
  prepare_local_maps(view);
  steering_ = Steering::Local;
  NeuralMap& att = *attraction_map_;
  NeuralMap& rep = *repulsion_map_;
  const double E = params_.binn.E, Rd = params_.forces.desired_distance;

  std::vector<SensedRobot> targets = attraction_targets(view.robots, hierarchy_, view.self.x, view.self.y);
  // A robot that loses sight of every robot it follows heads for where it
  // last saw one (its own memory, as the Escape robot remembers threats). A
  // searching robot (update_search) does so even while it sees others.
  bool heading_for_memory = false;
  const Eigen::Vector2d self_p(view.self.x, view.self.y);
  if (searching_) {
    if (!last_target_ || (*last_target_ - self_p).norm() <= Rd) {
      searching_ = false;  // got where it last saw whom it followed: follows whom it sees
      last_target_.reset();
    } else {
      targets.clear();
      heading_for_memory = true;
    }
  }
  if (heading_for_memory) {
    // keeps the memory: the robots it sees now are no nearer the Escape robot
  } else if (!targets.empty()) {
    const auto closest = std::min_element(targets.begin(), targets.end(), [&](const auto& a, const auto& b) {
      return distance(a, view.self) < distance(b, view.self);
    });
    last_target_ = Eigen::Vector2d(closest->x, closest->y);
    last_target_velocity_ = motion_.velocity(closest->id).value_or(Eigen::Vector2d::Zero());
    went_on_ = false;
  } else if (params_.remember_target && last_target_) {
    if ((*last_target_ - self_p).norm() <= params_.binn.cell_size && params_.go_on_when_lost && !went_on_ &&
        last_target_velocity_.norm() > kMovingSpeed) {
      // nobody where it last saw whom it followed: that robot moved on, so
      // does it, once, one sensing range the way that robot was going
      *last_target_ += params_.sensing_range * last_target_velocity_.normalized();
      went_on_ = true;
    }
    if ((*last_target_ - self_p).norm() <= params_.binn.cell_size) {
      last_target_.reset();  // got there and nobody is in sight: lost
    } else {
      heading_for_memory = true;
    }
  }
  stamp_robot_obstacles(att, view, &targets);
  for (const auto& t : targets) att.set_point_input(t.x, t.y, E);  // eq. (10)
  if (heading_for_memory) set_point_or_towards(att, view.self, last_target_->x(), last_target_->y(), E);
  int close = 0;
  std::vector<double> distances;
  distances.reserve(view.robots.size());
  for (const auto& r : view.robots) {
    const double d = distance(r, view.self);
    distances.push_back(d);
    if (d > 0.0 && d <= Rd) {
      ++close;
      // eq. (13), except that a robot nearer than robot_obstacle_distance is
      // a body in the way (-E) here too: +E gives a gradient only a cell or
      // two wide, so in a crowd two robots driven by repulsion alone closed in
      const bool body = params_.repulsion_bodies && d <= params_.forces.robot_obstacle_distance;
      rep.set_point_input(r.x, r.y, body ? -E : E);
    }
  }
  for (const auto& t : view.threats) rep.set_point_input(t.x, t.y, E);
  stamp_obstacles(att, view);
  stamp_obstacles(rep, view);
  att.grid().integrate(params_.binn.dt, params_.binn.iterations);
  rep.grid().integrate(params_.binn.dt, params_.binn.iterations);

  const auto here = att.cell_at(view.self.x, view.self.y);  // the centre cell of both maps
  if (!here) return Eigen::Vector2d::Zero();

  if (!distances.empty()) {  // Algorithm 1 needs neighbours to average over
    const RatioInputs ratio{average_neighbour_distance(distances, params_.adaptive.average_over),
                            neighbour_negative_activity(att.grid(), *here)};
    alpha_A_ = next_alpha_attraction(rule_, alpha_A_, ratio, Rd, params_.adaptive.stride,
                                     params_.adaptive.fixed_alpha_A);
  }

  // eq. (24): every term of a sum shares its map's command neuron.
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  const int lower = heading_for_memory ? 1 : lower_index_count(view.robots, hierarchy_);
  if (lower > 0 && (!targets.empty() || heading_for_memory)) {
    // (full_memory_pull: alpha_A falls while a follower is within R_d, which
    // would leave a searching robot pushed along by its own followers)
    const double weight = heading_for_memory && params_.full_memory_pull ? 1.0 : alpha_A_;
    force += weight * lower * towards(att, attraction_command(att.grid(), *here), view.self, params_.forces.C_A);
  }
  if (close > 0) {
    force += (1.0 - alpha_A_) * close *
             towards(rep, repulsion_command(rep.grid(), *here), view.self, params_.forces.C_R);
  }
  return force;
}

Eigen::Vector2d BinnController::separation_force(const SensorView& view) {
  prepare_local_maps(view);
  NeuralMap& rep = *repulsion_map_;
  int close = 0;
  for (const auto& r : view.robots) {
    const double d = distance(r, view.self);
    if (d > 0.0 && d <= params_.forces.desired_distance) {
      ++close;
      rep.set_point_input(r.x, r.y, params_.binn.E);
    }
  }
  stamp_obstacles(rep, view);
  rep.grid().integrate(params_.binn.dt, params_.binn.iterations);
  const auto here = rep.cell_at(view.self.x, view.self.y);
  if (close == 0 || !here) return Eigen::Vector2d::Zero();
  return (1.0 - alpha_A_) * close * towards(rep, repulsion_command(rep.grid(), *here), view.self, params_.forces.C_R);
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
