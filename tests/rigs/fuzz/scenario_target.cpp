#include "scenario_target.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shoal/agent/params_io.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "shoal/world/shape.hpp"
#include "shoal/world/world.hpp"

namespace shoal::fuzz {
namespace {

constexpr std::string_view kSource = "fuzz.yaml";
constexpr int kWorldSteps = 3;

[[noreturn]] void violated(std::string_view target, const std::string& what) {
  std::fprintf(stderr, "%.*s property violated: %s\n", static_cast<int>(target.size()), target.data(), what.c_str());
  std::abort();
}

/// "fuzz.yaml:LINE: FIELD: REASON" with LINE digits and FIELD, REASON non-empty.
bool well_formed(std::string_view m) {
  if (!m.starts_with(kSource) || m.size() <= kSource.size() || m[kSource.size()] != ':') return false;
  std::size_t i = kSource.size() + 1;
  const std::size_t digits = i;
  while (i < m.size() && std::isdigit(static_cast<unsigned char>(m[i]))) ++i;
  if (i == digits || m.substr(i, 2) != ": ") return false;
  const std::size_t field = i + 2;
  const std::size_t sep = m.find(": ", field);
  return sep != std::string_view::npos && sep > field && sep + 2 < m.size();
}

void check_scenario(const world::Scenario& s) {
  const auto finite_positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!finite_positive(s.arena.width) || !finite_positive(s.arena.height)) violated("scenario", "arena not positive");
  if (!finite_positive(s.dt) || !finite_positive(s.t_max) || !finite_positive(s.robot_radius) ||
      !finite_positive(s.max_speed) || !finite_positive(s.sensing_range) || !finite_positive(s.danger_radius)) {
    violated("scenario", "a size, period or speed is not positive and finite");
  }
  if (s.robots.empty()) violated("scenario", "no robots");
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const auto& r = s.robots[i];
    if (i > 0 && !(s.robots[i - 1].id < r.id)) violated("scenario", "robot ids not unique and ascending");
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.heading)) {
      violated("scenario", "robot pose not finite");
    }
    if (r.x < s.robot_radius || r.y < s.robot_radius || r.x > s.arena.width - s.robot_radius ||
        r.y > s.arena.height - s.robot_radius) {
      violated("scenario", "robot " + std::to_string(r.id) + " outside the arena");
    }
    for (const auto& o : s.obstacles) {
      if (world::disk_touches(world::shape_of(o), {r.x, r.y}, s.robot_radius)) {
        violated("scenario", "robot " + std::to_string(r.id) + " inside an obstacle");
      }
    }
  }
  for (const auto& o : s.obstacles) {
    bool points_finite = true;
    for (const auto& p : o.points) points_finite = points_finite && std::isfinite(p.x) && std::isfinite(p.y);
    const bool size_ok = o.shape == ShapeKind::Polygon ? o.points.size() >= 3 : finite_positive(o.radius);
    if (!std::isfinite(o.x) || !std::isfinite(o.y) || !size_ok || !points_finite || !std::isfinite(o.vx) ||
        !std::isfinite(o.vy)) {
      violated("scenario", "obstacle not finite or not positive");
    }
  }
  if (s.threats.empty()) violated("scenario", "no threats");
  for (const auto& t : s.threats) {
    if (!(t.x >= 0.0 && t.y >= 0.0 && t.x <= s.arena.width && t.y <= s.arena.height)) {
      violated("scenario", "threat outside the arena");
    }
  }
}

void step_world(world::Scenario s) {
  world::World w(std::move(s));
  for (int k = 0; k < kWorldSteps && !w.finished(); ++k) {
    std::vector<std::optional<Command>> commands(w.robot_count());
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
      const SensorView v = w.sense(i);
      if (!std::isfinite(v.self.x) || !std::isfinite(v.self.y)) violated("scenario", "world sensed a non-finite pose");
    }
    const WorldState st = w.advance(commands);
    for (const auto& r : st.robots) {
      if (!std::isfinite(r.x) || !std::isfinite(r.y)) violated("scenario", "world state not finite");
    }
  }
}

}  // namespace

int scenario_target(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<world::Scenario> scenario;
  try {
    scenario = world::parse_scenario(text, kSource);
  } catch (const world::ScenarioError& e) {
    if (!well_formed(e.what())) violated("scenario", std::string("error not 'file:line: field: reason': ") + e.what());
    return 0;
  } catch (const std::exception& e) {
    violated("scenario", std::string("an exception other than ScenarioError: ") + e.what());
  }
  check_scenario(*scenario);
  // A scenario the loader accepts must run: a World refusing it is a gap in the loader.
  try {
    step_world(std::move(*scenario));
  } catch (const std::exception& e) {
    violated("scenario", std::string("the World failed on an accepted scenario: ") + e.what());
  }
  return 0;
}

int params_target(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  agent::AgentParams p;
  try {
    p = agent::parse_params(text, kSource);
  } catch (const agent::ParamsError&) {
    return 0;
  } catch (const std::exception& e) {
    violated("params", std::string("an exception other than ParamsError: ") + e.what());
  }
  try {
    agent::validate(p, kSource);
    const agent::AgentParams again = agent::parse_params(agent::to_canonical_yaml(p), "canonical.yaml");
    if (agent::params_sha256(again) != agent::params_sha256(p)) violated("params", "canonical YAML does not round-trip");
  } catch (const std::exception& e) {
    violated("params", std::string("accepted parameters fail again: ") + e.what());
  }
  return 0;
}

}  // namespace shoal::fuzz
