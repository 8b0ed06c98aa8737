#include "shoal/observer/run_writer.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "shoal/contract/threat_event.hpp"
#include "shoal/observer/csv.hpp"
#include "shoal/observer/pictures.hpp"

namespace shoal::observer {
namespace {

std::ofstream open_for_write(const std::filesystem::path& p) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot be written", p.string()));
  return f;
}

void write_file(const std::filesystem::path& p, const std::string& text) {
  auto f = open_for_write(p);
  f << text;
  f.flush();
  if (!f) throw std::runtime_error(fmt::format("{}: write failed", p.string()));
}

}  // namespace

nlohmann::ordered_json points_json(const std::vector<Vec2>& points) {
  auto a = nlohmann::ordered_json::array();
  for (const Vec2& p : points) a.push_back({p.x, p.y});
  return a;
}

std::string run_info_json(const RunInfo& info) {
  nlohmann::ordered_json j;
  j["schema"] = "shoal.run_info/1";
  j["scenario_name"] = info.scenario_name;
  j["seed"] = info.seed;
  j["arena_width"] = info.arena.width;
  j["arena_height"] = info.arena.height;
  j["dt_s"] = info.dt_s;
  j["t_max_s"] = info.t_max_s;
  j["safe_distance"] = info.danger_radius;
  j["sensing_range"] = info.sensing_range;
  j["robot_radius"] = info.robot_radius;
  j["max_speed"] = info.max_speed;
  j["robot_ids"] = info.robot_ids;
  auto obstacles = nlohmann::ordered_json::array();
  for (const auto& o : info.obstacles) {
    nlohmann::ordered_json x = {{"x", o.x}, {"y", o.y}, {"radius", o.radius}, {"vx", o.vx}, {"vy", o.vy}, {"bounce", o.bounce}};
    x["shape"] = std::string(to_string(o.shape));
    if (o.shape != ShapeKind::Circle) x["points"] = points_json(o.points);
    if (!o.waypoints.empty()) {
      x["waypoints"] = points_json(o.waypoints);
      x["path_speed"] = o.path_speed;
      x["loop"] = o.loop;
    }
    obstacles.push_back(x);
  }
  j["obstacles"] = obstacles;
  auto threats = nlohmann::ordered_json::array();
  for (const auto& t : info.threats) threats.push_back({{"x", t.x}, {"y", t.y}, {"appear_at_s", t.appear_at_s}});
  j["threats"] = threats;
  j["method"] = info.method;
  j["params_sha256"] = info.params_sha256;
  return j.dump(2) + "\n";
}

RunWriter::RunWriter(std::filesystem::path dir, const RunInfo& info) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create directory: {}", dir_.string(), ec.message()));
  record_.info = info;
  write_file(dir_ / "scenario.yaml", info.scenario_text);
  write_file(dir_ / "run_info.json", run_info_json(info));
  trajectories_ = open_for_write(dir_ / "trajectories.csv");
  trajectories_ << "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n";
  events_ = open_for_write(dir_ / "events.csv");
  events_ << "t,step,kind,robot_id,other,detail\n";
  bool any_moving = false;
  for (const auto& o : info.obstacles) any_moving = any_moving || moves(o);
  if (any_moving) {
    obstacles_ = open_for_write(dir_ / "obstacles.csv");
    obstacles_ << "t,index,x,y\n";
  }
  trajectories_.flush();
  events_.flush();
}

RunWriter::~RunWriter() = default;

void RunWriter::add(const WorldState& in) {
  WorldState state = in;
  // mode changes are derived here, from what the bodies showed
  if (!record_.states.empty()) {
    const auto& prev = record_.states.back().robots;
    for (const auto& r : state.robots) {
      for (const auto& p : prev) {
        if (p.id == r.id && p.mode != r.mode) {
          state.events.push_back({EventKind::ModeChanged, r.id, static_cast<std::int64_t>(r.mode),
                                  fmt::format("{} -> {}", to_string(p.mode), to_string(r.mode))});
        }
      }
    }
  }
  for (const auto& r : state.robots) {
    trajectories_ << fmt::format("{:.10g},{},{},{},{},{},{},{},{}\n", state.time_s, r.id, r.x, r.y, r.heading, r.speed,
                                 to_string(r.mode), r.hierarchy, r.alpha_attraction);
  }
  for (const auto& e : state.events) {
    // where a threat appeared is known once it has (beside_swarm threats)
    if (e.kind == EventKind::ThreatAppeared && e.other >= 0 &&
        static_cast<std::size_t>(e.other) < record_.info.threats.size()) {
      if (const auto p = threat_appeared_position(e.detail)) {
        auto& t = record_.info.threats[static_cast<std::size_t>(e.other)];
        if (t.x != p->x || t.y != p->y) {
          t.x = p->x;
          t.y = p->y;
          info_changed_ = true;
        }
      }
    }
    events_ << fmt::format("{:.10g},{},{},{},{},{}\n", state.time_s, state.step, to_string(e.kind), e.robot_id, e.other,
                           csv_field(e.detail));
  }
  if (obstacles_.is_open()) {
    for (const auto& m : state.moving_obstacles) obstacles_ << fmt::format("{:.10g},{},{},{}\n", state.time_s, m.index, m.x, m.y);
    obstacles_.flush();
  }
  trajectories_.flush();
  events_.flush();
  if (!trajectories_ || !events_) throw std::runtime_error(fmt::format("{}: write failed", dir_.string()));
  record_.states.push_back(std::move(state));
}

void RunWriter::add_landscape(std::uint32_t robot_id, LandscapeFrame frame) {
  if (!landscapes_.is_open()) landscapes_ = open_for_write(dir_ / "landscapes.jsonl");
  nlohmann::ordered_json j;
  j["id"] = robot_id;
  j["step"] = frame.step;
  j["width"] = frame.width;
  j["height"] = frame.height;
  j["origin_x"] = frame.origin_x;
  j["origin_y"] = frame.origin_y;
  j["cell_size"] = frame.cell_size;
  j["activity"] = frame.activity;
  landscapes_ << j.dump() << '\n';
  landscapes_.flush();
  record_.landscapes[robot_id].push_back(std::move(frame));
}

Summary RunWriter::finish(const std::string& end_reason, bool complete, bool pictures) {
  Summary s = compute_summary(record_);
  s.complete = complete;
  s.success = s.success && complete;
  s.end_reason = end_reason;
  s.version = SHOAL_VERSION;
  if (info_changed_) write_file(dir_ / "run_info.json", run_info_json(record_.info));
  write_file(dir_ / "summary.json", to_json(s));
  if (pictures) write_pictures(record_, dir_);
  return s;
}

}  // namespace shoal::observer
