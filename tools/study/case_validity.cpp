#include "case_validity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "shoal/world/random_placement.hpp"

namespace shoal::study {
namespace {

// A beside_swarm threat has no position until it appears.
bool placed_when_it_appears(const world::Scenario& s, std::size_t k) {
  return k < s.threat_placements.size() && s.threat_placements[k].has_value();
}


// Margins of the checks [m]: a robot's body clear of static obstacles by
// this much, threats clear of robots' bodies and of obstacles, a moving
// obstacle clear of every robot when the run starts.
constexpr double kObstacleClearance = 0.5;
constexpr double kThreatClearance = 1.0;
constexpr double kMovingClearance = 2.0;
// Ground counts as free when a robot body fits with this margin; as safe when
// it is also this much beyond the danger radius of every threat.
constexpr double kFreeMargin = 0.3;
constexpr double kSafeMargin = 1.0;
constexpr double kCell = 1.0;  // grid of the room check [m]

bool is_static(const ObstacleInfo& o) { return o.vx == 0.0 && o.vy == 0.0; }

// Cells of a kCell grid over the arena that a robot could stand on
// (moving obstacles ignored: they pass), and those beyond every threat's
// danger radius.
struct Grid {
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> free, safe;
  int at(int i, int j) const { return j * nx + i; }
  double cx(int i) const { return (i + 0.5) * kCell; }
  double cy(int j) const { return (j + 0.5) * kCell; }
};

Grid make_grid(const world::Scenario& s) {
  Grid g;
  g.nx = std::max(1, static_cast<int>(std::floor(s.arena.width / kCell)));
  g.ny = std::max(1, static_cast<int>(std::floor(s.arena.height / kCell)));
  g.free.assign(static_cast<std::size_t>(g.nx) * g.ny, 1);
  const double edge = s.robot_radius + kFreeMargin;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.cx(i), y = g.cy(j);
      if (x < edge || y < edge || x > s.arena.width - edge || y > s.arena.height - edge) g.free[g.at(i, j)] = 0;
    }
  }
  // stamp each static circle onto the cells it blocks
  for (const auto& o : s.obstacles) {
    if (!is_static(o)) continue;
    const double r = o.radius + edge;
    const int i0 = std::max(0, static_cast<int>(std::floor((o.x - r) / kCell)));
    const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((o.x + r) / kCell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((o.y - r) / kCell)));
    const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor((o.y + r) / kCell)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (std::hypot(g.cx(i) - o.x, g.cy(j) - o.y) < r) g.free[g.at(i, j)] = 0;
      }
    }
  }
  g.safe = g.free;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (!g.safe[g.at(i, j)]) continue;
      for (std::size_t k = 0; k < s.threats.size(); ++k) {
        const auto& t = s.threats[k];
        if (placed_when_it_appears(s, k)) continue;
        if (std::hypot(g.cx(i) - t.x, g.cy(j) - t.y) < s.danger_radius + kSafeMargin) {
          g.safe[g.at(i, j)] = 0;
          break;
        }
      }
    }
  }
  return g;
}

// 4-connected flood fill over cells where `pass` holds, from `seeds`;
// labels[cell] = label for every cell reached. @return cells reached
std::size_t flood(const Grid& g, const std::vector<std::uint8_t>& pass, const std::vector<int>& seeds, int label,
                  std::vector<int>& labels) {
  std::vector<int> stack;
  for (int c : seeds) {
    if (pass[c] && labels[c] == 0) {
      labels[c] = label;
      stack.push_back(c);
    }
  }
  std::size_t n = 0;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    ++n;
    const int i = c % g.nx, j = c / g.nx;
    const std::array<std::array<int, 2>, 4> nb{{{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}}};
    for (const auto& [a, b] : nb) {
      if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
      const int d = g.at(a, b);
      if (pass[d] && labels[d] == 0) {
        labels[d] = label;
        stack.push_back(d);
      }
    }
  }
  return n;
}

// Largest region of safe cells that the swarm can walk to over free cells.
double reachable_room(const world::Scenario& s) {
  const Grid g = make_grid(s);
  std::vector<int> starts;
  for (const auto& r : s.robots) {
    const int i = std::clamp(static_cast<int>(std::floor(r.x / kCell)), 0, g.nx - 1);
    const int j = std::clamp(static_cast<int>(std::floor(r.y / kCell)), 0, g.ny - 1);
    starts.push_back(g.at(i, j));
  }
  std::vector<int> reach(g.free.size(), 0);
  flood(g, g.free, starts, 1, reach);
  std::vector<int> region(g.safe.size(), 0);
  std::size_t best = 0;
  int label = 0;
  for (std::size_t c = 0; c < g.safe.size(); ++c) {
    if (!g.safe[c] || region[c] != 0 || !reach[c]) continue;
    best = std::max(best, flood(g, g.safe, {static_cast<int>(c)}, ++label, region));
  }
  return static_cast<double>(best) * kCell * kCell;
}

}  // namespace

CaseValidity check_case(const world::Scenario& s) {
  CaseValidity v;
  auto fail = [&](std::string why) {
    if (v.ok) v.reason = std::move(why);
    v.ok = false;
  };
  const double rr = s.robot_radius;
  for (const auto& r : s.robots) {
    for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
      const auto& o = s.obstacles[k];
      const double gap = std::hypot(r.x - o.x, r.y - o.y) - o.radius - rr;
      const double need = is_static(o) ? kObstacleClearance : kMovingClearance;
      if (gap < need) fail(fmt::format("robot {} is {:.2f} m from obstacle circle {} (needs {} m)", r.id, gap, k, need));
    }
  }
  bool sensed = false;
  for (std::size_t k = 0; k < s.threats.size(); ++k) {
    const auto& t = s.threats[k];
    if (placed_when_it_appears(s, k)) continue;  // the world keeps it clear of walls and obstacles
    for (const auto& r : s.robots) {
      const double d = std::hypot(r.x - t.x, r.y - t.y);
      if (t.appear_at_s == 0.0 && d <= s.sensing_range) sensed = true;
      if (t.appear_at_s == 0.0 && d < rr + kThreatClearance) {
        fail(fmt::format("threat at ({}, {}) is inside or next to robot {}", t.x, t.y, r.id));
      }
    }
    for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
      const auto& o = s.obstacles[k];
      if (is_static(o) && std::hypot(t.x - o.x, t.y - o.y) < o.radius + kThreatClearance) {
        fail(fmt::format("threat at ({}, {}) is inside obstacle circle {}", t.x, t.y, k));
      }
    }
  }
  if (!sensed) fail("no robot senses a threat when the run starts");
  std::vector<std::array<double, 2>> pts;
  for (const auto& r : s.robots) pts.push_back({r.x, r.y});
  if (!world::sensing_graph_connected(pts, s.sensing_range)) fail("the robots are not one sensing-connected swarm");
  v.room_needed_m2 = static_cast<double>(s.robots.size()) * kRoomPerRobot;
  v.room_m2 = reachable_room(s);
  if (v.room_m2 < v.room_needed_m2) {
    fail(fmt::format("{:.0f} m^2 of reachable ground beyond the danger radius of {} m, the swarm needs {:.0f}", v.room_m2,
                     s.danger_radius, v.room_needed_m2));
  }
  return v;
}

}  // namespace shoal::study
