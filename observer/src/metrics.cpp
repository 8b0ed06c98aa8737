#include "shoal/observer/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "shoal/observer/sensing_groups.hpp"
#include "shoal/world/shape.hpp"

namespace shoal::observer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Smallest distance between two points (sort and sweep on x).
double min_pair_distance(std::vector<std::pair<double, double>> pts) {
  std::sort(pts.begin(), pts.end());
  double best = kInf;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = i + 1; j < pts.size() && pts[j].first - pts[i].first < best; ++j) {
      best = std::min(best, std::hypot(pts[j].first - pts[i].first, pts[j].second - pts[i].second));
    }
  }
  return best;
}

// Robots outside the swarm (the largest sensing-connected group), plus robots
// the world reports lost.
int count_lost_members(const RunInfo& info, const WorldState& last) {
  const SensingGroups groups = sensing_groups(last, info.sensing_range);
  int lost = 0;
  for (std::size_t i = 0; i < last.robots.size(); ++i) lost += groups.in_swarm(i) ? 0 : 1;
  return lost;
}

}  // namespace

EnergyModel default_energy_model() {
  // Mei et al. 2004 (Pioneer 3DX); see docs/runs.md, "Metrics".
  EnergyModel m;
  m.c4 = 7.4;
  m.c6 = 0.29;
  return m;
}

Summary compute_summary(const RunRecord& run, const EnergyModel& energy) {
  const RunInfo& info = run.info;
  Summary s;
  s.steps = static_cast<std::int64_t>(run.states.size());
  s.seed = info.seed;
  s.params_sha256 = info.params_sha256;
  s.method = info.method;
  s.scenario = info.scenario_name;
  for (const auto id : info.robot_ids) s.path_length_m[id] = 0.0;

  // escape time: start of the final uninterrupted run of escaped states
  for (auto it = run.states.rbegin(); it != run.states.rend() && it->escaped; ++it) s.escape_time_s = it->time_s;

  double min_sep = kInf, min_clear = kInf;
  std::map<std::uint32_t, double> last_speed;
  double energy_j = 0.0;
  const double dt = info.dt_s;
  std::vector<world::Shape> static_shapes;
  for (const auto& o : info.obstacles) static_shapes.push_back(world::shape_of(o));
  for (std::size_t k = 0; k < run.states.size(); ++k) {
    const WorldState& st = run.states[k];
    for (const auto& e : st.events) {
      if (e.kind == EventKind::AgentLost) s.agent_losses.push_back({e.robot_id, st.time_s, std::nullopt});
      if (e.kind == EventKind::AgentRejoined) {
        for (auto it = s.agent_losses.rbegin(); it != s.agent_losses.rend(); ++it) {
          if (it->robot == e.robot_id && !it->rejoined_time_s) {
            it->rejoined_time_s = st.time_s;
            break;
          }
        }
      }
      if (e.kind == EventKind::RobotCollision) ++s.robot_collisions;
      if (e.kind == EventKind::ObstacleCollision) ++s.obstacle_collisions;
      if (e.kind == EventKind::WallContact) ++s.wall_contacts;
    }
    std::vector<std::pair<double, double>> pts;
    pts.reserve(st.robots.size());
    // every obstacle where it is this step: clearance is measured to its true surface
    std::vector<world::Shape> shapes = static_shapes;
    for (const auto& m : st.moving_obstacles) {
      if (m.index < shapes.size()) shapes[m.index] = world::shape_at(info.obstacles[m.index], m.x, m.y);
    }
    const bool counting = !s.escape_time_s || st.time_s < *s.escape_time_s - 1e-9;
    for (const auto& r : st.robots) {
      pts.emplace_back(r.x, r.y);
      for (const auto& shape : shapes) {
        min_clear = std::min(min_clear, world::signed_distance(shape, {r.x, r.y}) - info.robot_radius);
      }
      const double prev = last_speed.count(r.id) ? last_speed[r.id] : 0.0;
      if (counting && dt > 0.0) energy_j += energy.power(r.speed, std::abs(r.speed - prev) / dt) * dt;
      last_speed[r.id] = r.speed;
      if (k + 1 < run.states.size()) {
        for (const auto& n : run.states[k + 1].robots) {
          if (n.id == r.id) {
            s.path_length_m[r.id] += std::hypot(n.x - r.x, n.y - r.y);
            break;
          }
        }
      }
    }
    min_sep = std::min(min_sep, min_pair_distance(std::move(pts)));
  }
  s.collisions = s.robot_collisions + s.obstacle_collisions + s.wall_contacts;
  s.min_separation_m = std::isfinite(min_sep) ? min_sep : 0.0;
  s.min_clearance_m = std::isfinite(min_clear) ? min_clear : 0.0;
  s.energy_kj = energy_j / 1000.0;
  s.lost_members = run.states.empty() ? 0 : count_lost_members(info, run.states.back());
  s.success = s.escape_time_s.has_value() && s.collisions == 0 && s.lost_members == 0;
  return s;
}

std::string to_json(const Summary& s) {
  nlohmann::ordered_json j;
  j["success"] = s.success && s.complete;
  j["complete"] = s.complete;
  j["end_reason"] = s.end_reason;
  j["escape_time_s"] = s.escape_time_s ? nlohmann::ordered_json(*s.escape_time_s) : nlohmann::ordered_json();
  j["energy_kj"] = s.energy_kj;
  j["collisions"] = s.collisions;
  j["robot_collisions"] = s.robot_collisions;
  j["obstacle_collisions"] = s.obstacle_collisions;
  j["wall_contacts"] = s.wall_contacts;
  j["lost_members"] = s.lost_members;
  if (!s.agent_losses.empty()) {
    // A rejoined robot is not lost: agents_lost counts the spells with no rejoin.
    nlohmann::ordered_json spells = nlohmann::ordered_json::array();
    std::map<std::uint32_t, bool> lost_at_end;
    for (const auto& l : s.agent_losses) {
      spells.push_back({{"robot", l.robot},
                        {"lost_time_s", l.lost_time_s},
                        {"rejoined_time_s", l.rejoined_time_s ? nlohmann::ordered_json(*l.rejoined_time_s)
                                                              : nlohmann::ordered_json()}});
      lost_at_end[l.robot] = !l.rejoined_time_s;
    }
    std::vector<std::uint32_t> still;
    for (const auto& [id, lost] : lost_at_end) {
      if (lost) still.push_back(id);
    }
    j["agents_lost"] = still;
    j["agent_losses"] = std::move(spells);
  }
  j["min_separation_m"] = s.min_separation_m;
  j["min_clearance_m"] = s.min_clearance_m;
  nlohmann::ordered_json paths = nlohmann::ordered_json::object();
  for (const auto& [id, len] : s.path_length_m) paths[std::to_string(id)] = len;
  j["path_length_m"] = paths;
  j["steps"] = s.steps;
  j["seed"] = s.seed;
  j["params_sha256"] = s.params_sha256;
  j["method"] = s.method;
  j["scenario"] = s.scenario;
  j["version"] = s.version;
  return j.dump(2) + "\n";
}

}  // namespace shoal::observer
