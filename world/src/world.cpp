#include "shoal/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "shoal/contract/threat_event.hpp"
#include "shoal/world/shape.hpp"
#include "shoal/world/spatial_grid.hpp"
#include "shoal/world/threat_placement.hpp"

namespace shoal::world {
namespace {

bool within(double dx, double dy, double r) { return dx * dx + dy * dy <= r * r; }

struct Body {
  std::uint32_t id = 0;
  double x = 0.0, y = 0.0;
  double heading = 0.0;
  Mode mode = Mode::Align;
  std::int32_t hierarchy = kNoHierarchy;
  double alpha = 0.5;
  bool lost = false;
  bool touching_wall = false;
};

// One obstacle as a rigid body: its shape relative to the reference point,
// where that point is now, and how it moves.
struct Obstacle {
  Shape local;     // the shape with its reference point at (0, 0)
  Bounds local_bounds;
  double reach = 0.0;  // farthest point of the shape from the reference point
  double x = 0.0, y = 0.0;
  double vx = 0.0, vy = 0.0;
  bool bounce = false;
  std::vector<Vec2> path;  // points to visit in turn (a loop ends with the start)
  double path_speed = 0.0;
  bool loop = false;
  std::size_t next = 0;    // the path point heading for; path.size() once arrived
  Shape placed;            // the shape where it is now

  void place() { placed = translated(local, x, y); }
};

Obstacle make_obstacle(const ObstacleInfo& o) {
  Obstacle b;
  b.local = shape_at(o, 0.0, 0.0);
  b.local_bounds = bounds(b.local);
  for (const Vec2& p : outline(b.local)) b.reach = std::max(b.reach, std::hypot(p.x, p.y));
  b.reach += kChordDeviation;  // chords lie inside the curve
  b.x = o.x;
  b.y = o.y;
  b.vx = o.vx;
  b.vy = o.vy;
  b.bounce = o.bounce;
  b.path = o.waypoints;
  b.path_speed = o.path_speed;
  b.loop = o.loop;
  if (o.loop && !b.path.empty()) b.path.push_back({o.x, o.y});
  double cycle = 0.0;
  for (std::size_t k = 0; k < b.path.size(); ++k) {
    const Vec2 from = k == 0 ? Vec2{o.x, o.y} : b.path[k - 1];
    cycle += std::hypot(b.path[k].x - from.x, b.path[k].y - from.y);
  }
  if (!(cycle > 0.0)) b.path.clear();  // a path that goes nowhere: it stands
  b.place();
  return b;
}

// Constant velocity; with bounce, the whole body's velocity flips on an axis
// when any part of it is beyond that axis's arena wall and still heading out.
void move_at_velocity(Obstacle& o, double dt, const Arena& arena) {
  o.x += o.vx * dt;
  o.y += o.vy * dt;
  if (!o.bounce) return;
  const double x0 = o.x + o.local_bounds.min.x, x1 = o.x + o.local_bounds.max.x;
  const double y0 = o.y + o.local_bounds.min.y, y1 = o.y + o.local_bounds.max.y;
  if ((x0 < 0.0 && o.vx < 0.0) || (x1 > arena.width && o.vx > 0.0)) o.vx = -o.vx;
  if ((y0 < 0.0 && o.vy < 0.0) || (y1 > arena.height && o.vy > 0.0)) o.vy = -o.vy;
}

// Along the path at path_speed, passing as many points as the step reaches.
void move_along_path(Obstacle& o, double dt) {
  double left = o.path_speed * dt;
  while (left > 0.0 && o.next < o.path.size()) {
    const Vec2 to = o.path[o.next];
    const double d = std::hypot(to.x - o.x, to.y - o.y);
    if (d <= left) {
      o.x = to.x;
      o.y = to.y;
      left -= d;
      ++o.next;
      if (o.next == o.path.size() && o.loop) o.next = 0;
    } else {
      o.x += (to.x - o.x) * (left / d);
      o.y += (to.y - o.y) * (left / d);
      left = 0.0;
    }
  }
}

}  // namespace

struct World::Impl {
  Scenario sc;
  SensingIndex index;
  std::vector<Body> bodies;
  std::vector<Obstacle> obstacles;
  std::vector<std::size_t> moving;  // indices of obstacles that move
  // Obstacles reaching further than kLargeReach cells of the grid from their
  // centre are checked one by one: in the grid, one 1e11 m box made every
  // query scan (1e11 / R_s)^2 cells (a fuzz input hung the world so).
  static constexpr double kLargeReach = 16.0;
  std::vector<std::uint32_t> large;
  std::vector<bool> is_large;  // per obstacle
  double max_obstacle_reach = 0.0;  // of the others
  std::int64_t step = 0;
  std::vector<bool> threat_announced;
  double last_threat_time = 0.0;
  std::optional<double> escaped_since;
  std::string finish_reason;
  std::set<std::pair<std::uint32_t, std::uint32_t>> robot_contacts;   // (id, id)
  std::set<std::pair<std::uint32_t, std::uint32_t>> obstacle_contacts;  // (id, obstacle index)
  SpatialGrid robot_grid;
  SpatialGrid static_grid;
  SpatialGrid moving_grid;
  std::vector<WorldEvent> pending;  // events raised between steps (lost, rejoined)
  std::vector<bool> threat_placed;  // a beside_swarm threat has its position
  std::deque<std::pair<double, Vec2>> centroids;  // (time, swarm centroid), for beside_swarm threats
  double course_window = 0.0;       // the longest course a beside_swarm threat looks back on [s]

  Impl(Scenario s, SensingIndex i)
      : sc(std::move(s)),
        index(i),
        robot_grid(sc.sensing_range),
        static_grid(sc.sensing_range),
        moving_grid(sc.sensing_range) {
    for (const auto& r : sc.robots) bodies.push_back(Body{r.id, r.x, r.y, r.heading});
    for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
      const auto& o = sc.obstacles[k];
      obstacles.push_back(make_obstacle(o));
      is_large.push_back(!(obstacles.back().reach <= kLargeReach * sc.sensing_range));
      if (is_large.back()) {
        large.push_back(static_cast<std::uint32_t>(k));
      } else {
        max_obstacle_reach = std::max(max_obstacle_reach, obstacles.back().reach);
      }
      if (moves(o)) {
        moving.push_back(k);
      } else if (!is_large.back()) {
        static_grid.insert(static_cast<std::uint32_t>(k), o.x, o.y);
      }
    }
    threat_announced.assign(sc.threats.size(), false);
    threat_placed.assign(sc.threats.size(), false);
    for (const auto& t : sc.threats) last_threat_time = std::max(last_threat_time, t.appear_at_s);
    for (const auto& p : sc.threat_placements) {
      if (p) course_window = std::max(course_window, p->course_window);
    }
    rebuild_dynamic_grids();
    place_appearing_threats();
  }

  const BesideSwarm* placement(std::size_t k) const {
    return k < sc.threat_placements.size() && sc.threat_placements[k] ? &*sc.threat_placements[k] : nullptr;
  }

  // The centroid of the robots still in the swarm, remembered while some
  // beside_swarm threat may still need the swarm's course.
  void record_centroid() {
    if (course_window <= 0.0) return;
    Vec2 c;
    int n = 0;
    for (const auto& b : bodies) {
      if (b.lost) continue;
      c.x += b.x;
      c.y += b.y;
      ++n;
    }
    if (n == 0) return;
    centroids.emplace_back(time(), Vec2{c.x / n, c.y / n});
    while (centroids.size() > 2 && centroids[1].first <= time() - course_window + 1e-9) centroids.pop_front();
  }

  SwarmCourse swarm_course(const BesideSwarm& place) const {
    SwarmCourse s;
    if (centroids.empty()) return s;
    s.centroid = centroids.back().second;
    // the course over the threat's window; a swarm that has not moved has the
    // course away from the nearest threat already there
    Vec2 from = centroids.front().second;
    for (const auto& [t, c] : centroids) {
      if (t >= time() - place.course_window - 1e-9) {
        from = c;
        break;
      }
    }
    Vec2 d{s.centroid.x - from.x, s.centroid.y - from.y};
    if (std::hypot(d.x, d.y) < 0.5) {
      d = Vec2{1.0, 0.0};
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < sc.threats.size(); ++k) {
        if (!threat_placed[k] || !threat_active(k)) continue;
        const Vec2 away{s.centroid.x - sc.threats[k].x, s.centroid.y - sc.threats[k].y};
        const double n = std::hypot(away.x, away.y);
        if (n > 1e-9 && n < best) {
          best = n;
          d = away;
        }
      }
    }
    const double n = std::hypot(d.x, d.y);
    s.direction = Vec2{d.x / n, d.y / n};
    for (const auto& b : bodies) {
      if (b.lost) continue;
      const double lateral = -(b.x - s.centroid.x) * s.direction.y + (b.y - s.centroid.y) * s.direction.x;
      s.left_edge = std::max(s.left_edge, lateral);
      s.right_edge = std::max(s.right_edge, -lateral);
    }
    return s;
  }

  // Fixes the position of every threat that appears now: fixed ones are
  // where the scenario says, beside_swarm ones beside the swarm as it is.
  void place_appearing_threats() {
    if (centroids.empty()) record_centroid();
    for (std::size_t k = 0; k < sc.threats.size(); ++k) {
      if (threat_placed[k] || !threat_active(k)) continue;
      const BesideSwarm* place = placement(k);
      if (place == nullptr) {
        threat_placed[k] = true;
        continue;
      }
      const auto blocked = [&](Vec2 p) {
        for (const auto& o : obstacles) {
          if (disk_touches(o.placed, p, kThreatClearance)) return true;
        }
        return false;
      };
      const Vec2 p = place_beside_swarm(*place, swarm_course(*place), sc.arena, blocked);
      sc.threats[k].x = p.x;
      sc.threats[k].y = p.y;
      threat_placed[k] = true;  // only now: its placeholder must not steer the course above
    }
  }

  double time() const { return static_cast<double>(step) * sc.dt; }
  bool threat_active(std::size_t k) const { return time() + 1e-9 >= sc.threats[k].appear_at_s; }

  void rebuild_dynamic_grids() {
    robot_grid.clear();
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      robot_grid.insert(static_cast<std::uint32_t>(i), bodies[i].x, bodies[i].y);
    }
    moving_grid.clear();
    for (std::size_t k : moving) {
      if (!is_large[k]) moving_grid.insert(static_cast<std::uint32_t>(k), obstacles[k].x, obstacles[k].y);
    }
  }

  // Robot indices within `radius` of (x, y), ascending index (= ascending id).
  void robots_near(double x, double y, double radius, std::vector<std::uint32_t>& out) const {
    if (index == SensingIndex::Grid) {
      robot_grid.query(x, y, radius, out);
      return;
    }
    out.clear();
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (within(bodies[i].x - x, bodies[i].y - y, radius)) out.push_back(static_cast<std::uint32_t>(i));
    }
  }

  // Obstacle indices whose bounding disk about the reference point comes
  // within `range` of (x, y), ascending: the candidates for exact tests.
  void obstacles_near(double x, double y, double range, std::vector<std::uint32_t>& out) const {
    out.clear();
    auto keep = [&](std::uint32_t k, double ox, double oy) {
      if (within(ox - x, oy - y, range + obstacles[k].reach)) out.push_back(k);
    };
    if (index == SensingIndex::Grid) {
      static_grid.for_each_candidate(x, y, range + max_obstacle_reach, keep);
      moving_grid.for_each_candidate(x, y, range + max_obstacle_reach, keep);
      for (const std::uint32_t k : large) keep(k, obstacles[k].x, obstacles[k].y);
    } else {
      for (std::size_t k = 0; k < obstacles.size(); ++k) keep(static_cast<std::uint32_t>(k), obstacles[k].x, obstacles[k].y);
    }
    std::sort(out.begin(), out.end());
  }

  void announce_threats(WorldState& st) {
    for (std::size_t k = 0; k < sc.threats.size(); ++k) {
      if (!threat_announced[k] && threat_active(k)) {
        threat_announced[k] = true;
        st.events.push_back({EventKind::ThreatAppeared, 0, static_cast<std::int64_t>(k),
                             threat_appeared_detail(k, sc.threats[k].x, sc.threats[k].y)});
      }
    }
  }

  // Validates and applies each robot's command; returns the speeds to move
  // at and records every robot's state at the start of the step.
  std::vector<double> apply_commands(std::span<const std::optional<Command>> commands, WorldState& st) {
    const double vmax = sc.max_speed;
    std::vector<double> speeds(bodies.size(), 0.0);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      Body& b = bodies[i];
      double speed = 0.0;
      const std::optional<Command> c = i < commands.size() ? commands[i] : std::nullopt;
      if (c && !b.lost) {
        if (c->robot_id != b.id || c->step != step) {
          st.events.push_back({EventKind::CommandRejected, b.id, c->step,
                               fmt::format("command for robot {} step {} at step {}", c->robot_id, c->step, step)});
        } else if (!std::isfinite(c->heading) || !std::isfinite(c->speed) || !std::isfinite(c->alpha_attraction)) {
          st.events.push_back({EventKind::CommandRejected, b.id, c->step, "non-finite heading, speed or alpha"});
        } else {
          speed = c->speed;
          if (speed < 0.0 || speed > vmax) {
            st.events.push_back({EventKind::CommandClamped, b.id, c->step,
                                 fmt::format("speed {} clamped to [0, {}]", speed, vmax)});
            speed = std::clamp(speed, 0.0, vmax);
          }
          b.heading = std::remainder(c->heading, 2.0 * M_PI);
          b.mode = c->mode;
          b.hierarchy = c->hierarchy;
          b.alpha = std::clamp(c->alpha_attraction, 0.0, 1.0);
        }
      }
      speeds[i] = speed;
      st.robots.push_back(RobotState{b.id, b.x, b.y, b.heading, speed, b.mode, b.hierarchy, b.alpha,
                                     b.lost ? RobotStatus::Lost : RobotStatus::Active});
    }
    return speeds;
  }

  // eq. (1)-(2); the arena walls stop a robot
  void move_robots(const std::vector<double>& speeds, WorldState& st) {
    const double dt = sc.dt, rr = sc.robot_radius;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      Body& b = bodies[i];
      const double nx = b.x + speeds[i] * dt * std::cos(b.heading);
      const double ny = b.y + speeds[i] * dt * std::sin(b.heading);
      b.x = std::clamp(nx, rr, sc.arena.width - rr);
      b.y = std::clamp(ny, rr, sc.arena.height - rr);
      const bool touching = b.x != nx || b.y != ny;
      if (touching && !b.touching_wall) st.events.push_back({EventKind::WallContact, b.id, 0, "arena boundary"});
      b.touching_wall = touching;
    }
  }

  void move_obstacles() {
    for (std::size_t k : moving) {
      Obstacle& o = obstacles[k];
      if (o.path.empty()) {
        move_at_velocity(o, sc.dt, sc.arena);
      } else {
        move_along_path(o, sc.dt);
      }
      o.place();
    }
  }

  // Contacts after the move, measured to the exact surfaces; an event marks
  // the onset of each contact.
  void detect_contacts(WorldState& st) {
    const double rr = sc.robot_radius;
    std::set<std::pair<std::uint32_t, std::uint32_t>> robot_now, obstacle_now;
    thread_local std::vector<std::uint32_t> near;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Body& b = bodies[i];
      robots_near(b.x, b.y, 2.0 * rr, near);
      for (std::uint32_t j : near) {
        if (j <= i) continue;
        const Body& o = bodies[j];
        if (std::hypot(b.x - o.x, b.y - o.y) < 2.0 * rr) robot_now.insert({b.id, o.id});
      }
      obstacles_near(b.x, b.y, rr, near);
      for (std::uint32_t k : near) {
        if (disk_touches(obstacles[k].placed, {b.x, b.y}, rr)) obstacle_now.insert({b.id, k});
      }
    }
    for (const auto& p : robot_now) {
      if (!robot_contacts.count(p)) {
        st.events.push_back({EventKind::RobotCollision, p.first, p.second, fmt::format("robots {} and {}", p.first, p.second)});
      }
    }
    for (const auto& p : obstacle_now) {
      if (!obstacle_contacts.count(p)) {
        st.events.push_back({EventKind::ObstacleCollision, p.first, p.second, fmt::format("obstacle {}", p.second)});
      }
    }
    robot_contacts = std::move(robot_now);
    obstacle_contacts = std::move(obstacle_now);
  }

  // The run ends at t_max, or once every threat has appeared and the swarm
  // has stayed escaped for end_after_escape.
  void apply_end_rule(bool escaped, double step_time) {
    if (escaped) {
      if (!escaped_since) escaped_since = step_time;
    } else {
      escaped_since.reset();
    }
    ++step;
    if (!finish_reason.empty()) return;
    const bool all_appeared = time() + 1e-9 >= last_threat_time;
    if (all_appeared && escaped_since && time() - *escaped_since >= sc.end_after_escape - 1e-9) {
      finish_reason = "escaped";
    } else if (time() >= sc.t_max - 1e-9) {
      finish_reason = "t_max";
    }
  }

  // Every robot still in the swarm (not lost) is at least the danger radius
  // from every threat that has appeared.
  bool escaped_now() const {
    for (const auto& b : bodies) {
      if (b.lost) continue;
      for (std::size_t k = 0; k < sc.threats.size(); ++k) {
        if (!threat_active(k)) continue;
        const auto& t = sc.threats[k];
        if (std::hypot(b.x - t.x, b.y - t.y) < sc.danger_radius) return false;
      }
    }
    return true;
  }
};

World::World(Scenario scenario, SensingIndex index) : impl_(std::make_unique<Impl>(std::move(scenario), index)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const Scenario& World::scenario() const { return impl_->sc; }
std::int64_t World::step() const { return impl_->step; }
double World::time() const { return impl_->time(); }
std::size_t World::robot_count() const { return impl_->bodies.size(); }
std::uint32_t World::robot_id(std::size_t index) const { return impl_->bodies.at(index).id; }

std::optional<std::size_t> World::index_of(std::uint32_t id) const {
  const auto& b = impl_->bodies;
  const auto it = std::lower_bound(b.begin(), b.end(), id, [](const Body& x, std::uint32_t v) { return x.id < v; });
  if (it == b.end() || it->id != id) return std::nullopt;
  return static_cast<std::size_t>(it - b.begin());
}

RunInfo World::run_info() const {
  const auto& s = impl_->sc;
  RunInfo info;
  info.scenario_name = s.name;
  info.scenario_text = s.source_text;
  info.seed = s.seed;
  info.arena = s.arena;
  info.dt_s = s.dt;
  info.t_max_s = s.t_max;
  info.danger_radius = s.danger_radius;
  info.sensing_range = s.sensing_range;
  info.robot_radius = s.robot_radius;
  info.max_speed = s.max_speed;
  for (const auto& r : s.robots) info.robot_ids.push_back(r.id);
  info.obstacles = s.obstacles;
  info.threats = s.threats;
  return info;
}

SensorView World::sense(std::size_t index) const {
  SensorView v;
  sense_into(index, v);
  return v;
}

void World::sense_into(std::size_t index, SensorView& v) const {
  const Impl& w = *impl_;
  const Body& me = w.bodies.at(index);
  v.robots.clear();
  v.obstacles.clear();
  v.threats.clear();
  v.robot_id = me.id;
  v.step = w.step;
  v.time_s = w.time();
  v.dt_s = w.sc.dt;
  v.arena = w.sc.arena;
  v.self = Pose{me.x, me.y, me.heading};
  const double R = w.sc.sensing_range;
  thread_local std::vector<std::uint32_t> near;
  w.robots_near(me.x, me.y, R, near);
  for (std::uint32_t j : near) {
    if (j == index) continue;
    const Body& o = w.bodies[j];
    v.robots.push_back(SensedRobot{o.id, o.x, o.y, o.mode, o.hierarchy});
  }
  w.obstacles_near(me.x, me.y, R, near);
  thread_local std::vector<BoundarySegment> seen;
  seen.clear();
  std::uint32_t piece = 0;
  for (std::uint32_t k : near) piece = boundary_within(w.obstacles[k].placed, {me.x, me.y}, R, piece, seen);
  v.obstacles.reserve(seen.size());
  for (const auto& s : seen) v.obstacles.push_back(SensedObstacle{s.a.x, s.a.y, s.b.x, s.b.y, s.piece});
  for (std::size_t k = 0; k < w.sc.threats.size(); ++k) {
    const auto& t = w.sc.threats[k];
    if (w.threat_active(k) && within(t.x - me.x, t.y - me.y, R)) v.threats.push_back(SensedThreat{t.x, t.y});
  }
}

WorldState World::advance(std::span<const std::optional<Command>> commands) {
  Impl& w = *impl_;
  WorldState st;
  st.step = w.step;
  st.time_s = w.time();
  st.events = std::move(w.pending);
  w.pending.clear();
  w.announce_threats(st);
  st.escaped = w.escaped_now();
  const std::vector<double> speeds = w.apply_commands(commands, st);
  for (std::size_t k : w.moving) st.moving_obstacles.push_back({static_cast<std::uint32_t>(k), w.obstacles[k].x, w.obstacles[k].y});
  w.move_robots(speeds, st);
  w.move_obstacles();
  w.rebuild_dynamic_grids();
  w.detect_contacts(st);
  w.apply_end_rule(st.escaped, st.time_s);
  w.record_centroid();
  w.place_appearing_threats();
  return st;
}

void World::mark_lost(std::size_t index, std::string reason) {
  Body& b = impl_->bodies.at(index);
  if (b.lost) return;
  b.lost = true;
  impl_->pending.push_back({EventKind::AgentLost, b.id, 0, std::move(reason)});
}

void World::mark_rejoined(std::size_t index) {
  Body& b = impl_->bodies.at(index);
  if (!b.lost) return;
  b.lost = false;
  impl_->pending.push_back({EventKind::AgentRejoined, b.id, 0, "agent rejoined"});
}

bool World::is_lost(std::size_t index) const { return impl_->bodies.at(index).lost; }
bool World::finished() const { return !impl_->finish_reason.empty(); }
std::string World::finish_reason() const { return impl_->finish_reason; }

}  // namespace shoal::world
