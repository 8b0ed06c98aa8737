#include "layout_families.hpp"

#include "generated_case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "case_validity.hpp"
#include "shoal/world/random_placement.hpp"
#include "shoal/world/scenario_loader.hpp"

namespace shoal::study {
namespace {

// As in the paper's cases (case_generator.cpp): R_s, robot radius, spacing.
constexpr double kSensing = 8.0;
constexpr double kRobotRadius = 0.2;
constexpr double kRobotSpacing = 2.5;
constexpr double kObstacleGap = 4.0;  // free space between two obstacles, so no narrow pockets
constexpr double kWallGap = 2.0;      // ... and between an obstacle and a wall

// The values each family cycles through (seed modulo their count).
constexpr std::array kSwarmSizes{5, 8, 10, 13, 16, 20, 25, 30, 35, 40, 45, 50};
constexpr std::array kArenaSides{50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150};
constexpr int kMaxClutter = 12;
constexpr int kMinMoving = 2, kMaxMoving = 4;
constexpr int kMinThreats = 2, kMaxThreats = 4;

using generated::dist;
using generated::Shape;
using generated::Threat;
using generated::Vec;
using Layout = generated::Case;

Vec rotate(Vec d, double a) { return {d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a)}; }
double degrees(double d) { return d * std::numbers::pi / 180.0; }

world::SplitMix64 stream(Family f, std::uint64_t seed, std::uint64_t salt) {
  // a hash of (family, seed, purpose): nearby SplitMix64 states would overlap
  world::SplitMix64 mixer(seed ^ (0xa0761d6478bd642fULL * (static_cast<std::uint64_t>(f) + 1)) ^ salt);
  return world::SplitMix64(mixer.next());
}

int cycle(std::uint64_t seed, std::size_t n) { return static_cast<int>(seed % n); }

class Placer {
 public:
  Placer(const LayoutSpec& spec, world::SplitMix64& rng) : s_(spec), rng_(rng) {}

  std::optional<Layout> place() {
    Layout out;
    place_threat();
    out.threats.push_back({threat_, 0.0});
    if (!place_robots(out)) return std::nullopt;
    if (!place_static(out)) return std::nullopt;
    if (!place_moving(out)) return std::nullopt;
    if (!place_later_threats(out)) return std::nullopt;
    return out;
  }

 private:
  const LayoutSpec& s_;
  world::SplitMix64& rng_;
  Vec threat_{0, 0};
  Vec away_{1, 0}, side_{0, 1};  // the swarm's side of the threat, and across it
  double scale_ = 1.0;           // the swarm's extent relative to 13 robots

  double u(double lo, double hi) { return rng_.uniform(lo, hi); }
  Vec along(double a, double s) const { return {threat_.x + a * away_.x + s * side_.x, threat_.y + a * away_.y + s * side_.y}; }
  bool inside(Vec p, double margin) const {
    return p.x >= margin && p.y >= margin && p.x <= s_.width - margin && p.y <= s_.height - margin;
  }

  void place_threat() {
    const double w = s_.width, h = s_.height;
    switch (s_.threat) {
      case ThreatPlace::Corner: {
        const bool fx = rng_.uniform() < 0.5, fy = rng_.uniform() < 0.5;
        const double x = u(8.0, 20.0), y = u(8.0, 20.0);
        threat_ = {fx ? w - x : x, fy ? h - y : y};
        const Vec diag{(fx ? -1.0 : 1.0) * std::numbers::sqrt2 / 2, (fy ? -1.0 : 1.0) * std::numbers::sqrt2 / 2};
        away_ = rotate(diag, degrees(u(-20.0, 20.0)));
        break;
      }
      case ThreatPlace::Wall: {
        const int wall = static_cast<int>(rng_.uniform() * 4.0);  // left, right, bottom, top
        const double off = u(6.0, 14.0);
        const double at = u(0.3, 0.7);
        const std::array<Vec, 4> pos{{{off, at * h}, {w - off, at * h}, {at * w, off}, {at * w, h - off}}};
        const std::array<Vec, 4> inward{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
        threat_ = pos[wall];
        away_ = rotate(inward[wall], degrees(u(-80.0, 80.0)));
        break;
      }
      case ThreatPlace::Centre: {
        threat_ = {w / 2 + u(-0.1, 0.1) * w, h / 2 + u(-0.1, 0.1) * h};
        away_ = rotate({1, 0}, u(0.0, 2.0 * std::numbers::pi));
        break;
      }
    }
    side_ = {-away_.y, away_.x};
  }

  // A connected group on one side of the threat, exactly one robot sensing it.
  bool place_robots(Layout& out) {
    scale_ = std::sqrt(std::max(0.25, s_.robots / 13.0));
    const double depth = 13.0 * scale_, half_width = 11.0 * scale_;
    for (int tries = 0; tries < 400 * s_.robots && static_cast<int>(out.robots.size()) < s_.robots; ++tries) {
      const bool first = out.robots.empty();
      Vec p{};
      if (first) {
        const double a = u(4.0, kSensing - 1.0);
        p = along(a * 0.8, a * 0.6 * (rng_.uniform() - 0.5));
      } else {
        p = along(u(kSensing + 1.0, kSensing + 1.0 + depth), u(-half_width, half_width));
        if (dist(p, threat_) <= kSensing + 0.5) continue;
      }
      if (!inside(p, 2.0)) continue;
      bool spaced = true;
      for (const auto& q : out.robots) spaced = spaced && dist(p, q) >= kRobotSpacing;
      if (spaced) out.robots.push_back(p);
    }
    if (static_cast<int>(out.robots.size()) != s_.robots) return false;
    if (dist(out.robots[0], threat_) > kSensing - 0.5) return false;
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : out.robots) pts.push_back({p.x, p.y});
    return world::sensing_graph_connected(pts, kSensing - 1.0);
  }

  Shape random_shape(Vec at, double size_lo, double size_hi) {
    Shape sh;
    sh.box = rng_.uniform() < 0.6;
    sh.c = at;
    if (sh.box) {  // whole-metre sides on a half-metre grid, as the paper's boxes
      sh.hx = std::round(u(size_lo, size_hi)) / 2.0;
      sh.hy = std::round(u(size_lo, size_hi)) / 2.0;
      sh.c = {std::round(at.x) + (static_cast<int>(2 * sh.hx) % 2 ? 0.5 : 0.0),
              std::round(at.y) + (static_cast<int>(2 * sh.hy) % 2 ? 0.5 : 0.0)};
    } else {
      sh.hx = u(size_lo, size_hi) / 2.0;
    }
    return sh;
  }

  bool clear(const Shape& sh, const Layout& out, double robot_margin) const {
    for (const auto& p : out.robots) {
      if (dist(p, sh.c) < sh.radius() + robot_margin) return false;
    }
    for (const auto& t : out.threats) {
      if (dist(t.p, sh.c) < sh.radius() + 3.0) return false;
    }
    for (const auto& o : out.shapes) {
      if (dist(sh.c, o.c) < sh.radius() + o.radius() + kObstacleGap) return false;
    }
    return true;
  }

  bool place_static(Layout& out) {
    const double depth = 13.0 * scale_, half_width = 11.0 * scale_;
    int placed = 0;
    for (int tries = 0; tries < 500 * (s_.static_obstacles + 1) && placed < s_.static_obstacles; ++tries) {
      const Vec at = s_.scattered ? Vec{u(0.0, s_.width), u(0.0, s_.height)}
                                  : along(u(depth + 7.0, depth + 23.0), u(-half_width - 3.0, half_width + 3.0));
      const Shape sh = random_shape(at, 2.0, 7.0);
      if (!inside(sh.c, sh.radius() + kWallGap) || !clear(sh, out, 3.0)) continue;
      out.shapes.push_back(sh);
      ++placed;
    }
    return placed == s_.static_obstacles;
  }

  // The first moving obstacle crosses the swarm's way out about when the
  // swarm would get there (as in the moving family); the others start
  // anywhere, heading anywhere. Every one bounces off the walls.
  bool place_moving(Layout& out) {
    const double depth = 13.0 * scale_;
    int placed = 0;
    for (int tries = 0; tries < 500 * (s_.moving_obstacles + 1) && placed < s_.moving_obstacles; ++tries) {
      const double speed = u(0.3, 0.6);
      Shape sh{};
      double margin = 4.0;
      if (placed == 0) {
        const double a = u(depth + 3.0, depth + 13.0);
        const double t_cross = u(0.6, 1.4) * a / 0.8;  // the leader moves at about 0.8 m/s
        const double dir = rng_.uniform() < 0.5 ? 1.0 : -1.0;
        sh = random_shape(along(a, -dir * speed * t_cross), 2.0, 4.0);
        sh.v = {dir * speed * side_.x, dir * speed * side_.y};
      } else {
        sh = random_shape({u(0.0, s_.width), u(0.0, s_.height)}, 2.0, 4.0);
        const Vec d = rotate({1, 0}, u(0.0, 2.0 * std::numbers::pi));
        sh.v = {speed * d.x, speed * d.y};
        margin = 6.0;
      }
      if (!inside(sh.c, sh.radius() + 0.5) || !clear(sh, out, margin)) continue;
      out.shapes.push_back(sh);
      ++placed;
    }
    return placed == s_.moving_obstacles;
  }

  // Later threats appear beside the swarm's expected way out (as in the
  // new-threats family), the first at 15-25 s, each next 8-14 s after the
  // one before, so all of them while the swarm is still on its way and its
  // place can be foreseen; nearer the line than there (4-9 m against
  // 9-13 m), since a threat no robot comes within R_s of leaves the swarm
  // unsafe with no way to know.
  bool place_later_threats(Layout& out) {
    double t = u(15.0, 25.0);
    double last = 0.0;
    for (int k = 1; k < s_.threats; ++k) {
      const double reach = std::clamp(u(0.7, 1.0) * (5.0 + 0.8 * t) - 3.0, 8.0, 30.0);
      const double flank = (rng_.uniform() < 0.5 ? -1.0 : 1.0) * u(4.0, 9.0);
      const Vec p = along(reach, flank);
      if (!inside(p, 2.0)) return false;
      for (const auto& sh : out.shapes) {
        if (sh.v.x == 0.0 && sh.v.y == 0.0 && dist(p, sh.c) < sh.radius() + 2.0) return false;
      }
      out.threats.push_back({p, std::round(t * 10.0) / 10.0});
      last = out.threats.back().t;
      t += u(8.0, 14.0);
    }
    out.t_max = std::max(s_.t_max, std::ceil(last + 75.0));
    return true;
  }
};

std::string layout_comment(const LayoutSpec& s) {
  return fmt::format("# layout: threat {}, {} robots, arena {} x {} m, static obstacles: {}{}, moving (bouncing): {}, threats: {}\n",
                     to_string(s.threat), s.robots, s.width, s.height, s.static_obstacles,
                     s.scattered ? " anywhere" : " across the way out", s.moving_obstacles, s.threats);
}

std::string to_yaml(Family family, std::uint64_t seed, const LayoutSpec& spec, const Layout& c) {
  generated::CaseHeader h;
  h.family = std::string(to_string(family));
  h.seed = seed;
  h.comment = layout_comment(spec);
  h.width = spec.width;
  h.height = spec.height;
  h.danger_radius = spec.danger_radius;
  h.sensing_range = kSensing;
  h.robot_radius = kRobotRadius;
  h.moving_bounce = true;
  return generated::case_yaml(h, c);
}

}  // namespace

std::string_view to_string(ThreatPlace p) {
  switch (p) {
    case ThreatPlace::Corner: return "in a corner";
    case ThreatPlace::Wall: return "beside a wall";
    case ThreatPlace::Centre: return "near the centre";
  }
  return "?";
}

bool is_layout_family(Family f) {
  switch (f) {
    case Family::ThreatAnywhere:
    case Family::SwarmSize:
    case Family::ArenaSize:
    case Family::Clutter:
    case Family::MovingBounce:
    case Family::MultiThreat: return true;
    default: return false;
  }
}

std::vector<Family> layout_families() {
  return {Family::ThreatAnywhere, Family::SwarmSize, Family::ArenaSize, Family::Clutter, Family::MovingBounce,
          Family::MultiThreat};
}

std::string_view family_summary(Family f) {
  switch (f) {
    case Family::Static: return "the paper's layout: a threat in a corner, 13 robots, a 70 m arena, 3-5 static obstacles across the way out";
    case Family::Moving: return "the paper's layout with 2 static obstacles and one moving obstacle crossing the way out";
    case Family::NewThreats: return "the paper's layout with two more threats appearing 3-6.5 m beyond the swarm's flank, wherever it is when they appear";
    case Family::ThreatAnywhere: return "the threat in a corner, beside a wall or near the arena's centre (cycling with the seed), the swarm on a random side of it";
    case Family::SwarmSize: return "5 to 50 robots (5, 8, 10, 13, 16, 20, 25, 30, 35, 40, 45, 50), the arena 70 sqrt(N/13) m a side, at least 70 m";
    case Family::ArenaSize: return "arenas 50 to 150 m wide (steps of 10 m, cycling) and 50 to 150 m high (random, steps of 5 m), 13 robots";
    case Family::Clutter: return "0 to 12 static obstacles (boxes and circles 2-7 m) anywhere in a 70 m arena";
    case Family::MovingBounce: return "2 to 4 moving obstacles (0.3-0.6 m/s) that bounce off the walls, one crossing the way out, plus 2 static ones";
    case Family::MultiThreat: return "2 to 4 threats: the first at the start, the others 8-14 s apart from 15-25 s on, 4-9 m beside the swarm's expected way out";
  }
  return "";
}

LayoutSpec layout_spec(Family f, std::uint64_t seed) {
  if (!is_layout_family(f)) throw std::invalid_argument(fmt::format("{} is not a layout family", to_string(f)));
  world::SplitMix64 rng = stream(f, seed, 0x5bd1e995ULL);
  LayoutSpec s;
  s.static_obstacles = 3 + static_cast<int>(rng.uniform() * 3.0);  // 3-5, as the static family
  switch (f) {
    case Family::ThreatAnywhere:
      s.threat = std::array{ThreatPlace::Corner, ThreatPlace::Wall, ThreatPlace::Centre}[cycle(seed, 3)];
      break;
    case Family::SwarmSize: {
      s.robots = kSwarmSizes[cycle(seed, kSwarmSizes.size())];
      // the area grows with the swarm: 70 m for 13 robots or fewer, to 5 m
      const double side = 70.0 * std::sqrt(std::max(1.0, s.robots / 13.0));
      s.width = s.height = 5.0 * std::ceil(side / 5.0);
      break;
    }
    case Family::ArenaSize:
      s.width = kArenaSides[cycle(seed, kArenaSides.size())];
      s.height = 50.0 + 5.0 * std::floor(rng.uniform() * 21.0);  // 50-150 m in steps of 5
      break;
    case Family::Clutter:
      s.static_obstacles = cycle(seed, kMaxClutter + 1);
      s.scattered = true;
      break;
    case Family::MovingBounce:
      s.static_obstacles = 2;  // as the moving family
      s.moving_obstacles = kMinMoving + cycle(seed, kMaxMoving - kMinMoving + 1);
      break;
    case Family::MultiThreat: s.threats = kMinThreats + cycle(seed, kMaxThreats - kMinThreats + 1); break;
    default: break;
  }
  return s;
}

std::string generate_layout_case(Family f, std::uint64_t seed) {
  const LayoutSpec spec = layout_spec(f, seed);
  world::SplitMix64 rng = stream(f, seed, 0);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const auto layout = Placer(spec, rng).place();
    if (!layout) continue;
    std::string yaml = to_yaml(f, seed, spec, *layout);
    // accepted only as the world loads it: a loader error here is a generator bug
    const world::Scenario scenario = world::parse_scenario(yaml, fmt::format("{}-{:03d}.yaml", to_string(f), seed));
    if (check_case(scenario).ok) return yaml;
  }
  throw std::runtime_error(fmt::format("no valid {} case for seed {}", to_string(f), seed));
}

}  // namespace shoal::study
