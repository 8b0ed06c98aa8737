#include "case_generator.hpp"

#include "generated_case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "layout_families.hpp"
#include "shoal/world/random_placement.hpp"

namespace shoal::study {
namespace {

// Case constants (docs/studies.md): the paper's 70 x 70 m arena, 13 robots,
// R_s = 8 m, danger radius kCaseDangerRadius.
constexpr double kArena = 70.0;
constexpr int kRobots = 13;
constexpr double kSensing = 8.0;
constexpr double kDangerRadius = kCaseDangerRadius;
constexpr double kRobotRadius = 0.2;
constexpr double kObstacleGap = 4.0;  // free space between two obstacles, so no narrow pockets

using generated::Case;
using generated::dist;
using generated::Shape;
using generated::Threat;
using generated::Vec;

struct Frame {
  bool fx, fy;
  Vec map(Vec p) const { return {fx ? kArena - p.x : p.x, fy ? kArena - p.y : p.y}; }
  Vec map_dir(Vec d) const { return {fx ? -d.x : d.x, fy ? -d.y : d.y}; }
};

bool inside(Vec p, double margin) { return p.x >= margin && p.y >= margin && p.x <= kArena - margin && p.y <= kArena - margin; }

bool shape_clear_of(const Shape& s, const std::vector<Shape>& others) {
  for (const auto& o : others) {
    if (dist(s.c, o.c) < s.radius() + o.radius() + kObstacleGap) return false;
  }
  return true;
}

// A safe point (at least the danger radius from every threat, clear of static obstacles) exists.
bool safe_region_exists(const std::vector<Threat>& threats) {
  for (double x = 1.0; x < kArena; x += 1.0) {
    for (double y = 1.0; y < kArena; y += 1.0) {
      bool ok = true;
      for (const auto& t : threats) ok = ok && (t.beside || dist({x, y}, t.p) >= kDangerRadius + 2.0);
      if (ok) return true;
    }
  }
  return false;
}

std::optional<Case> try_case(Family family, world::SplitMix64& rng) {
  Case c;
  const Frame f{rng.uniform() < 0.5, rng.uniform() < 0.5};
  const Vec threat = f.map({rng.uniform(8.0, 20.0), rng.uniform(8.0, 20.0)});
  c.threats.push_back({threat, 0.0});
  // the escape direction, for placing obstacles across the way out
  const Vec away = f.map_dir({std::numbers::sqrt2 / 2, std::numbers::sqrt2 / 2});
  const Vec side{-away.y, away.x};
  auto along = [&](double a, double s) { return Vec{threat.x + a * away.x + s * side.x, threat.y + a * away.y + s * side.y}; };

  // robots: a connected group around the threat, exactly one of them sensing it
  for (int tries = 0; tries < 4000 && static_cast<int>(c.robots.size()) < kRobots; ++tries) {
    const bool first = c.robots.empty();
    const double a = first ? rng.uniform(4.0, kSensing - 1.0) : rng.uniform(kSensing + 1.0, 22.0);
    const double s = rng.uniform(-11.0, 11.0);
    const Vec p = first ? along(a * 0.8, a * 0.6 * (rng.uniform() - 0.5)) : along(a, s);
    if (!inside(p, 2.0)) continue;
    if (!first && dist(p, threat) <= kSensing + 0.5) continue;
    bool spaced = true;
    for (const auto& q : c.robots) spaced = spaced && dist(p, q) >= 2.5;
    if (!spaced) continue;
    c.robots.push_back(p);
  }
  if (static_cast<int>(c.robots.size()) != kRobots) return std::nullopt;
  if (dist(c.robots[0], threat) > kSensing - 0.5) return std::nullopt;
  std::vector<std::array<double, 2>> pts;
  for (const auto& p : c.robots) pts.push_back({p.x, p.y});
  if (!world::sensing_graph_connected(pts, kSensing - 1.0)) return std::nullopt;

  auto clear_of_robots = [&](const Shape& s, double margin) {
    for (const auto& p : c.robots) {
      if (dist(p, s.c) < s.radius() + margin) return false;
    }
    return dist(threat, s.c) >= s.radius() + 3.0;
  };
  auto random_shape = [&](Vec at, double size_lo, double size_hi) {
    Shape s;
    s.box = rng.uniform() < 0.6;
    s.c = at;
    if (s.box) {
      s.hx = std::round(rng.uniform(size_lo, size_hi)) / 2.0;
      s.hy = std::round(rng.uniform(size_lo, size_hi)) / 2.0;
      s.c = {std::round(at.x) + (static_cast<int>(2 * s.hx) % 2 ? 0.5 : 0.0),
             std::round(at.y) + (static_cast<int>(2 * s.hy) % 2 ? 0.5 : 0.0)};
    } else {
      s.hx = rng.uniform(size_lo, size_hi) / 2.0;
    }
    return s;
  };

  const int n_static = family == Family::Moving ? 2 : 3 + static_cast<int>(rng.uniform() * 3.0);
  for (int tries = 0; tries < 500 && static_cast<int>(c.shapes.size()) < n_static; ++tries) {
    Shape s = random_shape(along(rng.uniform(20.0, 36.0), rng.uniform(-14.0, 14.0)), 2.0, 7.0);
    if (!inside({s.c.x, s.c.y}, s.radius() + 1.0) || !shape_clear_of(s, c.shapes) || !clear_of_robots(s, 3.0)) continue;
    c.shapes.push_back(s);
  }
  if (static_cast<int>(c.shapes.size()) != n_static) return std::nullopt;

  if (family == Family::Moving) {
    // one obstacle that moves across the way out (Fig. 5), reaching the
    // escape line about when the swarm would
    const int n_moving = 1;
    int placed = 0;
    for (int tries = 0; tries < 500 && placed < n_moving; ++tries) {
      const double a = rng.uniform(16.0, 26.0);   // where it crosses the escape line
      const double speed = rng.uniform(0.3, 0.6);
      const double t_cross = rng.uniform(0.6, 1.4) * a / 0.8;  // the leader moves at about 0.8 m/s
      const double dir = rng.uniform() < 0.5 ? 1.0 : -1.0;
      Shape s = random_shape(along(a, -dir * speed * t_cross), 2.0, 4.0);
      s.v = {dir * speed * side.x, dir * speed * side.y};
      if (!inside(s.c, s.radius() + 0.5) || !clear_of_robots(s, 4.0) || !shape_clear_of(s, c.shapes)) continue;
      c.shapes.push_back(s);
      ++placed;
    }
    if (placed != n_moving) return std::nullopt;
  }
  if (family == Family::NewThreats) {
    // two more threats that appear 3-6.5 m beyond the swarm's flank,
    // wherever it is by then (Fig. 6: seen by a robot on the flank), the
    // first while it escapes, the second about where it comes to rest.
    // Placed beside the swarm's expected way out instead, 9 of 12 failed
    // tuning runs had a threat no robot ever came within R_s of.
    const double t2 = rng.uniform(18.0, 28.0), t3 = rng.uniform(36.0, 46.0);
    auto flank = [&] { return (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.uniform(3.0, 6.5); };
    for (const double t : {t2, t3}) {
      const double ahead = rng.uniform(-4.0, 2.0);
      c.threats.push_back({{0.0, 0.0}, t, Vec{ahead, flank()}});
    }
  }
  if (!safe_region_exists(c.threats)) return std::nullopt;
  return c;
}

std::string to_yaml(Family family, std::uint64_t seed, const Case& c) {
  generated::CaseHeader h;
  h.family = std::string(to_string(family));
  h.seed = seed;
  h.width = h.height = kArena;
  h.danger_radius = kDangerRadius;
  h.sensing_range = kSensing;
  h.robot_radius = kRobotRadius;
  return generated::case_yaml(h, c);
}

}  // namespace

std::optional<Family> family_from_string(std::string_view s) {
  if (s == "static") return Family::Static;
  if (s == "moving") return Family::Moving;
  if (s == "new-threats") return Family::NewThreats;
  if (s == "threat-anywhere") return Family::ThreatAnywhere;
  if (s == "swarm-size") return Family::SwarmSize;
  if (s == "arena-size") return Family::ArenaSize;
  if (s == "clutter") return Family::Clutter;
  if (s == "moving-bounce") return Family::MovingBounce;
  if (s == "multi-threat") return Family::MultiThreat;
  return std::nullopt;
}

std::string_view to_string(Family f) {
  switch (f) {
    case Family::Static: return "static";
    case Family::Moving: return "moving";
    case Family::NewThreats: return "new-threats";
    case Family::ThreatAnywhere: return "threat-anywhere";
    case Family::SwarmSize: return "swarm-size";
    case Family::ArenaSize: return "arena-size";
    case Family::Clutter: return "clutter";
    case Family::MovingBounce: return "moving-bounce";
    case Family::MultiThreat: return "multi-threat";
  }
  return "?";
}

std::string_view family_names() {
  return "static, moving, new-threats, threat-anywhere, swarm-size, arena-size, clutter, moving-bounce, multi-threat";
}

std::string generate_case(Family family, std::uint64_t seed) {
  if (is_layout_family(family)) return generate_layout_case(family, seed);
  // Seed the stream with a hash of (family, seed): SplitMix64 states that
  // differ by a multiple of its increment would give overlapping streams.
  world::SplitMix64 mixer(seed ^ (0xa0761d6478bd642fULL * (static_cast<std::uint64_t>(family) + 1)));
  world::SplitMix64 rng(mixer.next());
  for (int attempt = 0; attempt < 10000; ++attempt) {
    if (auto c = try_case(family, rng)) return to_yaml(family, seed, *c);
  }
  throw std::runtime_error(fmt::format("no valid {} case for seed {}", to_string(family), seed));
}

}  // namespace shoal::study
