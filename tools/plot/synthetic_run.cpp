#include "synthetic_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "shoal/observer/run_writer.hpp"

namespace shoal::plot {

namespace {

namespace fs = std::filesystem;

struct Vec {
  double x = 0.0;
  double y = 0.0;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y}; }
double norm(Vec a) { return std::hypot(a.x, a.y); }
Vec unit(Vec a) {
  const double n = norm(a);
  return n > 1e-12 ? Vec{a.x / n, a.y / n} : Vec{0.0, 0.0};
}

/// Deterministic pseudo-random numbers in [0, 1) (no dependence on <random> implementations).
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : s_(seed) {}
  double next() {
    s_ = s_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s_ >> 11) / 9007199254740992.0;
  }

 private:
  std::uint64_t s_;
};

double reflect(double x, double lo, double hi) {
  const double span = hi - lo;
  double u = std::fmod(x - lo, 2.0 * span);
  if (u < 0.0) u += 2.0 * span;
  return lo + (u <= span ? u : 2.0 * span - u);
}

/// A landscape shaped like a settled BINN map: a positive peak at `goal`
/// decaying with distance, negative around obstacles and known threats.
observer::LandscapeFrame landscape(std::int64_t step, int w, int h, Vec origin, double cell, Vec goal,
                                   const std::vector<std::pair<Vec, double>>& obstacles,
                                   const std::vector<Vec>& threats) {
  observer::LandscapeFrame f;
  f.step = step;
  f.width = w;
  f.height = h;
  f.origin_x = origin.x;
  f.origin_y = origin.y;
  f.cell_size = cell;
  f.activity.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const Vec c{origin.x + ix * cell, origin.y + iy * cell};
      // Falls ~13x per metre like the paper's A=15 map, floored to stay away from denormals.
      double v = 0.82 * std::exp(-2.56 * norm(c - goal));
      for (const auto& [o, r] : obstacles) v -= std::exp(-std::max(0.0, norm(c - o) - r) / 0.7);
      for (const auto& t : threats) v -= 0.9 * std::exp(-norm(c - t) / 2.0);
      f.activity[static_cast<std::size_t>(iy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ix)] =
          std::clamp(v, -1.0, 1.0);
    }
  }
  return f;
}

}  // namespace

observer::RunRecord make_synthetic_run(const SyntheticOptions& opts) {
  observer::RunRecord run;
  RunInfo& info = run.info;
  info.scenario_name = "synthetic_viz_fixture";
  info.scenario_text = "# synthetic run written by shoal-plot-fixture (not a simulator run)\n";
  info.seed = 7;
  info.arena = {70.0, 70.0};
  info.dt_s = opts.dt_s;
  info.t_max_s = opts.duration_s;
  info.danger_radius = 40.0;
  info.sensing_range = 8.0;
  info.robot_radius = 0.2;
  info.max_speed = 1.4;
  info.method = "scripted-fixture";
  info.obstacles = {{35.0, 33.0, 3.0, 0.0, 0.0, false},
                    {24.0, 44.0, 2.5, 0.0, 0.0, false},
                    {52.0, 50.0, 2.5, -0.6, 0.0, true}};
  info.threats = {{15.0, 15.0, 0.0}, {41.0, 45.0, 25.0}};

  const int n = std::max(1, opts.robots);
  Lcg rng(info.seed);
  std::vector<Vec> pos;
  // The disc grows with n (and after repeated misses) so placement always ends.
  double spread = std::max(6.5, 1.0 * std::sqrt(static_cast<double>(n)));
  int misses = 0;
  while (static_cast<int>(pos.size()) < n) {
    if (++misses > 1000) spread *= 1.1, misses = 0;
    const double a = 2.0 * std::numbers::pi * rng.next();
    const double r = spread * std::sqrt(rng.next());
    const Vec p{21.0 + r * std::cos(a), 22.0 + r * std::sin(a)};
    bool clear = p.x > 1.0 && p.y > 1.0 && p.x < info.arena.width - 1.0 && p.y < info.arena.height - 1.0;
    for (const auto& q : pos) clear = clear && norm(p - q) > 1.3;
    if (clear) pos.push_back(p), misses = 0;
  }
  for (int i = 0; i < n; ++i) info.robot_ids.push_back(static_cast<std::uint32_t>(i + 1));

  std::vector<Mode> mode(static_cast<std::size_t>(n), Mode::Align);
  std::vector<std::int32_t> hierarchy(static_cast<std::size_t>(n), kNoHierarchy);
  std::vector<double> heading(static_cast<std::size_t>(n), 0.0);
  std::vector<bool> seen_threat(info.threats.size(), false);
  std::vector<Vec> known_threats;
  int escaper = -1;
  const int lost_robot = n - 1;
  const double lost_from = 0.62 * opts.duration_s;
  const double lost_until = 0.72 * opts.duration_s;
  const auto steps = static_cast<std::int64_t>(std::llround(opts.duration_s / opts.dt_s));

  for (std::int64_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * opts.dt_s;
    WorldState state;
    state.step = k;
    state.time_s = t;
    std::vector<Mode> before = mode;

    // Threat appearance and detection: the robot nearest a newly seen threat escapes.
    for (std::size_t j = 0; j < info.threats.size(); ++j) {
      const ThreatInfo& th = info.threats[j];
      if (th.appear_at_s > t + 1e-9) continue;
      if (std::abs(th.appear_at_s - t) < opts.dt_s / 2.0) {
        state.events.push_back({EventKind::ThreatAppeared, 0, static_cast<std::int64_t>(j), "scheduled"});
      }
      if (seen_threat[j]) continue;
      int nearest = -1;
      double best = info.sensing_range + 6.0;  // generous: the fixture must exercise the switch
      for (int i = 0; i < n; ++i) {
        if (i == escaper) continue;  // a new threat is detected by another robot (Fig. 6(c))
        const double d = norm(pos[static_cast<std::size_t>(i)] - Vec{th.x, th.y});
        if (d < best) best = d, nearest = i;
      }
      if (nearest >= 0) {
        seen_threat[j] = true;
        known_threats.push_back({th.x, th.y});
        if (escaper >= 0 && escaper != nearest) mode[static_cast<std::size_t>(escaper)] = Mode::Follow;
        escaper = nearest;
        mode[static_cast<std::size_t>(nearest)] = Mode::Escape;
      }
    }
    // Align robots that sense an Escape/Follow neighbour follow.
    for (int i = 0; i < n; ++i) {
      if (before[static_cast<std::size_t>(i)] != Mode::Align || mode[static_cast<std::size_t>(i)] != Mode::Align) continue;
      for (int j = 0; j < n; ++j) {
        if (j != i && before[static_cast<std::size_t>(j)] != Mode::Align &&
            norm(pos[static_cast<std::size_t>(i)] - pos[static_cast<std::size_t>(j)]) < info.sensing_range * 0.6) {
          mode[static_cast<std::size_t>(i)] = Mode::Follow;
          break;
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      hierarchy[u] = mode[u] == Mode::Escape ? 1 : (mode[u] == Mode::Align ? kNoHierarchy : 0);
    }
    for (int pass = 0; pass < 3; ++pass) {
      for (int i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (mode[u] != Mode::Follow) continue;
        std::int32_t best = 1000;
        for (int j = 0; j < n; ++j) {
          const auto v = static_cast<std::size_t>(j);
          if (j != i && hierarchy[v] > 0 && norm(pos[u] - pos[v]) < info.sensing_range) best = std::min(best, hierarchy[v]);
        }
        hierarchy[u] = best < 1000 ? best + 1 : 2;
      }
    }
    for (int i = 0; i < n; ++i) {
      if (mode[static_cast<std::size_t>(i)] != before[static_cast<std::size_t>(i)]) {
        state.events.push_back({EventKind::ModeChanged, static_cast<std::uint32_t>(i + 1),
                                static_cast<std::int64_t>(mode[static_cast<std::size_t>(i)]), ""});
      }
    }
    const bool lost_now = t >= lost_from && t < lost_until;
    if (std::abs(t - lost_from) < opts.dt_s / 2.0) {
      state.events.push_back({EventKind::AgentLost, static_cast<std::uint32_t>(lost_robot + 1), 0, "fixture: silent"});
    }
    if (std::abs(t - lost_until) < opts.dt_s / 2.0) {
      state.events.push_back({EventKind::AgentRejoined, static_cast<std::uint32_t>(lost_robot + 1), 0, ""});
    }

    // Moving obstacle positions this step (constant velocity, bouncing).
    std::vector<std::pair<Vec, double>> obstacles_now;
    for (std::size_t j = 0; j < info.obstacles.size(); ++j) {
      const ObstacleInfo& o = info.obstacles[j];
      Vec p{o.x, o.y};
      if (o.vx != 0.0 || o.vy != 0.0) {
        p = {reflect(o.x + o.vx * t, o.radius, info.arena.width - o.radius),
             reflect(o.y + o.vy * t, o.radius, info.arena.height - o.radius)};
        state.moving_obstacles.push_back({static_cast<std::uint32_t>(j), p.x, p.y});
      }
      obstacles_now.push_back({p, o.radius});
    }

    // Commands: escaper flees the known threats, followers chase their leader.
    std::vector<Vec> velocity(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      Vec v{0.0, 0.0};
      double speed = 0.0;
      if (mode[u] == Mode::Escape) {
        for (const auto& th : known_threats) v = v + (1.0 / std::max(1.0, norm(pos[u] - th))) * unit(pos[u] - th);
        speed = 1.2;
      } else if (mode[u] == Mode::Follow && escaper >= 0) {
        const Vec to = pos[static_cast<std::size_t>(escaper)] - pos[u];
        v = unit(to);
        speed = std::clamp(0.6 * (norm(to) - 2.0), 0.0, 1.4);
      }
      Vec avoid{0.0, 0.0};
      for (const auto& [o, r] : obstacles_now) {
        const double gap = norm(pos[u] - o) - r;
        if (gap < 3.0) avoid = avoid + (1.5 / std::max(0.2, gap)) * unit(pos[u] - o);
      }
      for (int j = 0; j < n; ++j) {
        const double d = norm(pos[u] - pos[static_cast<std::size_t>(j)]);
        if (j != i && d < 1.0) avoid = avoid + (0.5 / std::max(0.1, d)) * unit(pos[u] - pos[static_cast<std::size_t>(j)]);
      }
      if (speed > 0.0) v = unit(unit(v) + avoid);
      if (i == lost_robot && lost_now) speed = 0.0;
      if (speed > 0.0 && norm(v) > 0.0) heading[u] = std::atan2(v.y, v.x);
      velocity[u] = speed * v;

      RobotState r;
      r.id = static_cast<std::uint32_t>(i + 1);
      r.x = pos[u].x;
      r.y = pos[u].y;
      r.heading = heading[u];
      r.speed = speed;
      r.mode = mode[u];
      r.hierarchy = hierarchy[u];
      r.alpha_attraction = mode[u] == Mode::Follow ? 0.5 + 0.3 * std::sin(t / 5.0 + i) : 0.5;
      r.status = (i == lost_robot && lost_now) ? RobotStatus::Lost : RobotStatus::Active;
      state.robots.push_back(r);
    }

    if (opts.landscapes && escaper >= 0 && k % std::max(1, opts.landscape_every_steps) == 0) {
      const Vec me = pos[static_cast<std::size_t>(escaper)];
      Vec away{0.0, 0.0};
      for (const auto& th : known_threats) away = away + unit(me - th);
      const Vec goal{std::clamp(me.x + 20.0 * unit(away).x, 2.0, 68.0), std::clamp(me.y + 20.0 * unit(away).y, 2.0, 68.0)};
      // Robot 1's whole-arena map (the Escape robot's kind), robot 2's local 21x21 map around itself.
      run.landscapes[1].push_back(landscape(k, 70, 70, {0.5, 0.5}, 1.0, goal, obstacles_now, known_threats));
      if (n >= 2) {
        const Vec c = pos[1];
        run.landscapes[2].push_back(landscape(k, 21, 21, {std::floor(c.x) - 10.0 + 0.5, std::floor(c.y) - 10.0 + 0.5},
                                              1.0, pos[static_cast<std::size_t>(escaper)], obstacles_now, known_threats));
      }
    }
    run.states.push_back(std::move(state));

    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      pos[u] = pos[u] + opts.dt_s * velocity[u];
      pos[u].x = std::clamp(pos[u].x, info.robot_radius, info.arena.width - info.robot_radius);
      pos[u].y = std::clamp(pos[u].y, info.robot_radius, info.arena.height - info.robot_radius);
    }
  }
  return run;
}

namespace {

std::ofstream open_out(const fs::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out.precision(17);
  return out;
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void write_run_dir_fixture(const observer::RunRecord& run, const fs::path& dir) {
  fs::create_directories(dir);
  const RunInfo& info = run.info;
  open_out(dir / "run_info.json") << observer::run_info_json(info);
  open_out(dir / "scenario.yaml") << info.scenario_text;

  auto traj = open_out(dir / "trajectories.csv");
  auto events = open_out(dir / "events.csv");
  auto obstacles = open_out(dir / "obstacles.csv");
  traj << "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n";
  events << "t,step,kind,robot_id,other,detail\n";
  obstacles << "t,index,x,y\n";
  for (const auto& s : run.states) {
    for (const auto& r : s.robots) {
      traj << s.time_s << ',' << r.id << ',' << r.x << ',' << r.y << ',' << r.heading << ',' << r.speed << ','
           << to_string(r.mode) << ',' << r.hierarchy << ',' << r.alpha_attraction << '\n';
    }
    for (const auto& e : s.events) {
      events << s.time_s << ',' << s.step << ',' << to_string(e.kind) << ',' << e.robot_id << ',' << e.other << ','
             << csv_quote(e.detail) << '\n';
    }
    for (const auto& o : s.moving_obstacles) obstacles << s.time_s << ',' << o.index << ',' << o.x << ',' << o.y << '\n';
  }
  if (!run.landscapes.empty()) {
    auto out = open_out(dir / "landscapes.jsonl");
    for (const auto& [id, frames] : run.landscapes) {
      for (const auto& f : frames) {
        std::string line = "{\"id\":" + std::to_string(id) + ",\"step\":" + std::to_string(f.step) +
                           ",\"width\":" + std::to_string(f.width) + ",\"height\":" + std::to_string(f.height);
        char buffer[128];
        std::snprintf(buffer, sizeof buffer, ",\"origin_x\":%.17g,\"origin_y\":%.17g", f.origin_x, f.origin_y);
        line += buffer;
        std::snprintf(buffer, sizeof buffer, ",\"cell_size\":%.17g,\"activity\":[", f.cell_size);
        line += buffer;
        for (std::size_t i = 0; i < f.activity.size(); ++i) {
          std::snprintf(buffer, sizeof buffer, i == 0 ? "%.5g" : ",%.5g", f.activity[i]);
          line += buffer;
        }
        out << line << "]}\n";
      }
    }
  }
}

}  // namespace shoal::plot
