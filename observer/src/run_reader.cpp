#include "shoal/observer/run_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace shoal::observer {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunReadError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// One CSV record split into fields (RFC 4180 quoting, no embedded newlines).
std::vector<std::string> split_csv(std::string_view line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw RunReadError(where + ": unterminated quoted field");
  fields.push_back(std::move(field));
  return fields;
}

/// A CSV file read whole, with its columns found by header name.
class CsvTable {
 public:
  CsvTable(const fs::path& path, const std::vector<std::string>& required) : name_(path.filename().string()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RunReadError(path.string() + ": cannot open");
    std::string line;
    std::size_t line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) continue;
      auto fields = split_csv(line, name_ + ":" + std::to_string(line_no));
      if (header_.empty()) {
        for (std::size_t i = 0; i < fields.size(); ++i) header_[fields[i]] = i;
        continue;
      }
      if (fields.size() < header_.size()) {
        throw RunReadError(name_ + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                           " fields, header has " + std::to_string(header_.size()));
      }
      rows_.push_back({line_no, std::move(fields)});
    }
    if (header_.empty()) throw RunReadError(name_ + ": empty file (no header)");
    for (const auto& column : required) {
      if (!header_.contains(column)) throw RunReadError(name_ + ": missing column '" + column + "'");
    }
  }

  std::size_t size() const { return rows_.size(); }
  bool has(const std::string& column) const { return header_.contains(column); }

  const std::string& text(std::size_t row, const std::string& column) const {
    return rows_[row].fields[header_.at(column)];
  }

  double number(std::size_t row, const std::string& column) const {
    const std::string& s = text(row, column);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
      throw RunReadError(where(row) + ": column '" + column + "': not a finite number: '" + s + "'");
    }
    return v;
  }

  std::int64_t integer(std::size_t row, const std::string& column) const {
    const std::string& s = text(row, column);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) {
      throw RunReadError(where(row) + ": column '" + column + "': not an integer: '" + s + "'");
    }
    return v;
  }

  std::string where(std::size_t row) const { return name_ + ":" + std::to_string(rows_[row].line_no); }

 private:
  struct Row {
    std::size_t line_no = 0;
    std::vector<std::string> fields;
  };
  std::string name_;
  std::map<std::string, std::size_t> header_;
  std::vector<Row> rows_;
};

std::optional<Mode> parse_mode(const std::string& s) {
  if (s == "align" || s == "0") return Mode::Align;
  if (s == "escape" || s == "1") return Mode::Escape;
  if (s == "follow" || s == "2") return Mode::Follow;
  return std::nullopt;
}

std::optional<EventKind> parse_event_kind(const std::string& s) {
  for (int k = 0; k <= static_cast<int>(EventKind::ModeChanged); ++k) {
    const auto kind = static_cast<EventKind>(k);
    if (to_string(kind) == s) return kind;
  }
  return std::nullopt;
}

template <typename T>
T field(const json& j, const char* key, const std::string& source, std::optional<T> fallback = std::nullopt) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) {
    if (fallback) return *fallback;
    throw RunReadError(source + ": missing key '" + key + "'");
  }
  try {
    return it->get<T>();
  } catch (const json::exception& e) {
    throw RunReadError(source + ": key '" + key + "': " + e.what());
  }
}

double finite_field(const json& j, const char* key, const std::string& source, std::optional<double> fallback = std::nullopt) {
  const auto it = j.find(key);
  if (it != j.end() && !it->is_null() && !it->is_number()) {
    throw RunReadError(source + ": key '" + key + "' must be a number");
  }
  const double v = field<double>(j, key, source, fallback);
  if (!std::isfinite(v)) throw RunReadError(source + ": key '" + key + "' must be finite");
  return v;
}

/// A list of finite [x, y] pairs.
std::vector<Vec2> read_points(const json& j, const char* key, const std::string& source) {
  const auto list = field<json>(j, key, source);
  if (!list.is_array()) throw RunReadError(source + ": key '" + key + "' must be a list of [x, y]");
  std::vector<Vec2> out;
  for (const json& p : list) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      throw RunReadError(source + ": key '" + key + "' must be a list of [x, y]");
    }
    const Vec2 v{p[0].get<double>(), p[1].get<double>()};
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw RunReadError(source + ": key '" + key + "' must be finite");
    out.push_back(v);
  }
  return out;
}

/// Index of the state stamped `t` (exact within float noise), else the last before it.
std::optional<std::size_t> state_at_time(const std::vector<WorldState>& states, double t) {
  if (states.empty()) return std::nullopt;
  const auto it = std::upper_bound(states.begin(), states.end(), t + 1e-9,
                                   [](double v, const WorldState& s) { return v < s.time_s; });
  if (it == states.begin()) return std::nullopt;
  return static_cast<std::size_t>(std::distance(states.begin(), it)) - 1;
}

void read_trajectories(const fs::path& path, RunRecord& run, bool& has_status) {
  const CsvTable csv(path, {"t", "id", "x", "y", "heading", "speed", "mode", "hierarchy", "alpha_A"});
  has_status = csv.has("status");
  std::set<std::uint32_t> ids_in_state;
  for (std::size_t row = 0; row < csv.size(); ++row) {
    const double t = csv.number(row, "t");
    if (run.states.empty() || t != run.states.back().time_s) {
      if (!run.states.empty() && t < run.states.back().time_s) {
        throw RunReadError(csv.where(row) + ": t = " + csv.text(row, "t") + " goes back in time");
      }
      WorldState state;
      state.time_s = t;
      state.step = run.info.dt_s > 0.0 ? std::llround(t / run.info.dt_s) : static_cast<std::int64_t>(run.states.size());
      run.states.push_back(std::move(state));
      ids_in_state.clear();
    }
    RobotState r;
    const std::int64_t id = csv.integer(row, "id");
    if (id < 0 || id > static_cast<std::int64_t>(UINT32_MAX)) throw RunReadError(csv.where(row) + ": id out of range");
    r.id = static_cast<std::uint32_t>(id);
    if (!ids_in_state.insert(r.id).second) {
      throw RunReadError(csv.where(row) + ": robot " + std::to_string(id) + " appears twice at t = " + csv.text(row, "t"));
    }
    r.x = csv.number(row, "x");
    r.y = csv.number(row, "y");
    r.heading = csv.number(row, "heading");
    r.speed = csv.number(row, "speed");
    const auto mode = parse_mode(csv.text(row, "mode"));
    if (!mode) throw RunReadError(csv.where(row) + ": mode must be align, escape or follow, got '" + csv.text(row, "mode") + "'");
    r.mode = *mode;
    r.hierarchy = static_cast<std::int32_t>(csv.integer(row, "hierarchy"));
    r.alpha_attraction = csv.number(row, "alpha_A");
    if (has_status) {
      const std::string& s = csv.text(row, "status");
      if (s == "active" || s == "0") {
        r.status = RobotStatus::Active;
      } else if (s == "lost" || s == "1") {
        r.status = RobotStatus::Lost;
      } else {
        throw RunReadError(csv.where(row) + ": status must be active or lost, got '" + s + "'");
      }
    }
    run.states.back().robots.push_back(r);
  }
  for (auto& s : run.states) {
    std::sort(s.robots.begin(), s.robots.end(), [](const RobotState& a, const RobotState& b) { return a.id < b.id; });
  }
}

void read_events(const fs::path& path, RunRecord& run, RunReadReport& report) {
  const CsvTable csv(path, {"t", "kind"});
  std::map<std::int64_t, std::size_t> by_step;
  for (std::size_t k = 0; k < run.states.size(); ++k) by_step.emplace(run.states[k].step, k);
  std::size_t skipped = 0;
  std::size_t unplaced = 0;
  for (std::size_t row = 0; row < csv.size(); ++row) {
    const auto kind = parse_event_kind(csv.text(row, "kind"));
    if (!kind) {
      ++skipped;
      continue;
    }
    WorldEvent e;
    e.kind = *kind;
    if (csv.has("robot_id") && !csv.text(row, "robot_id").empty()) {
      e.robot_id = static_cast<std::uint32_t>(csv.integer(row, "robot_id"));
    }
    if (csv.has("other") && !csv.text(row, "other").empty()) e.other = csv.integer(row, "other");
    if (csv.has("detail")) e.detail = csv.text(row, "detail");
    std::optional<std::size_t> target;
    if (csv.has("step") && !csv.text(row, "step").empty()) {
      const auto it = by_step.find(csv.integer(row, "step"));
      if (it != by_step.end()) target = it->second;
    }
    if (!target) target = state_at_time(run.states, csv.number(row, "t"));
    if (!target) {
      ++unplaced;
      continue;
    }
    run.states[*target].events.push_back(std::move(e));
  }
  if (skipped > 0) report.notes.push_back("events.csv: " + std::to_string(skipped) + " events of unknown kind skipped");
  if (unplaced > 0) report.notes.push_back("events.csv: " + std::to_string(unplaced) + " events before the first step skipped");
}

/// Status from agent_lost / agent_rejoined events when trajectories.csv has no status column.
void rebuild_status(RunRecord& run) {
  std::set<std::uint32_t> lost;
  for (auto& state : run.states) {
    for (const auto& e : state.events) {
      if (e.kind == EventKind::AgentLost) lost.insert(e.robot_id);
      if (e.kind == EventKind::AgentRejoined) lost.erase(e.robot_id);
    }
    for (auto& r : state.robots) r.status = lost.contains(r.id) ? RobotStatus::Lost : RobotStatus::Active;
  }
}

void read_obstacles(const fs::path& path, RunRecord& run) {
  const CsvTable csv(path, {"t", "index", "x", "y"});
  for (std::size_t row = 0; row < csv.size(); ++row) {
    const std::int64_t index = csv.integer(row, "index");
    if (index < 0 || static_cast<std::size_t>(index) >= run.info.obstacles.size()) {
      throw RunReadError(csv.where(row) + ": obstacle index " + std::to_string(index) + " not in run_info.json (" +
                         std::to_string(run.info.obstacles.size()) + " obstacles)");
    }
    const auto k = state_at_time(run.states, csv.number(row, "t"));
    if (!k) continue;
    run.states[*k].moving_obstacles.push_back(
        {static_cast<std::uint32_t>(index), csv.number(row, "x"), csv.number(row, "y")});
  }
}

void read_landscapes(const fs::path& path, RunRecord& run) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunReadError(path.string() + ": cannot open");
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::string where = "landscapes.jsonl:" + std::to_string(line_no);
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      throw RunReadError(where + ": " + e.what());
    }
    LandscapeFrame frame;
    const auto id = field<std::uint32_t>(j, "id", where);
    frame.step = field<std::int64_t>(j, "step", where);
    frame.width = field<int>(j, "width", where);
    frame.height = field<int>(j, "height", where);
    frame.origin_x = finite_field(j, "origin_x", where);
    frame.origin_y = finite_field(j, "origin_y", where);
    frame.cell_size = finite_field(j, "cell_size", where);
    frame.activity = field<std::vector<double>>(j, "activity", where);
    if (frame.width <= 0 || frame.height <= 0 || !(frame.cell_size > 0.0)) {
      throw RunReadError(where + ": width, height and cell_size must be > 0");
    }
    if (frame.activity.size() != static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height)) {
      throw RunReadError(where + ": activity has " + std::to_string(frame.activity.size()) + " values, width*height = " +
                         std::to_string(frame.width * frame.height));
    }
    run.landscapes[id].push_back(std::move(frame));
  }
  for (auto& [id, frames] : run.landscapes) {
    std::stable_sort(frames.begin(), frames.end(), [](const LandscapeFrame& a, const LandscapeFrame& b) { return a.step < b.step; });
  }
}

void read_summary(const fs::path& path, RunRecord& run, RunReadReport& report) {
  json j;
  try {
    j = json::parse(read_text(path));
  } catch (const json::exception& e) {
    report.notes.push_back("summary.json ignored: " + std::string(e.what()));
    return;
  }
  const auto it = j.find("escape_time_s");
  if (it == j.end() || !it->is_number()) return;
  const double t_escape = it->get<double>();
  for (auto& s : run.states) s.escaped = s.time_s + 1e-9 >= t_escape;
}

}  // namespace

RunInfo parse_run_info(const std::string& json_text, const std::string& source) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::exception& e) {
    throw RunReadError(source + ": " + e.what());
  }
  if (!j.is_object()) throw RunReadError(source + ": top level must be an object");
  if (j.contains("schema")) {
    const auto schema = field<std::string>(j, "schema", source);
    if (schema.rfind("shoal.run_info/1", 0) != 0) throw RunReadError(source + ": unsupported schema '" + schema + "'");
  }
  RunInfo info;
  info.scenario_name = field<std::string>(j, "scenario_name", source, std::string());
  info.seed = field<std::uint64_t>(j, "seed", source, std::uint64_t{0});
  info.arena.width = finite_field(j, "arena_width", source);
  info.arena.height = finite_field(j, "arena_height", source);
  if (!(info.arena.width > 0.0) || !(info.arena.height > 0.0)) {
    throw RunReadError(source + ": arena_width and arena_height must be > 0");
  }
  info.dt_s = finite_field(j, "dt_s", source);
  if (!(info.dt_s > 0.0)) throw RunReadError(source + ": dt_s must be > 0");
  info.t_max_s = finite_field(j, "t_max_s", source, 0.0);
  info.danger_radius = finite_field(j, "safe_distance", source, 0.0);
  info.sensing_range = finite_field(j, "sensing_range", source, 0.0);
  info.robot_radius = finite_field(j, "robot_radius", source, 0.0);
  info.max_speed = finite_field(j, "max_speed", source, 0.0);
  info.robot_ids = field<std::vector<std::uint32_t>>(j, "robot_ids", source);
  info.method = field<std::string>(j, "method", source, std::string());
  info.params_sha256 = field<std::string>(j, "params_sha256", source, std::string());

  const auto obstacles = field<json>(j, "obstacles", source);
  if (!obstacles.is_array()) throw RunReadError(source + ": obstacles must be an array");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string where = source + ": obstacles[" + std::to_string(i) + "]";
    const json& o = obstacles[i];
    if (!o.is_object()) throw RunReadError(where + " must be an object");
    ObstacleInfo ob;
    ob.x = finite_field(o, "x", where);
    ob.y = finite_field(o, "y", where);
    ob.radius = finite_field(o, "radius", where);
    ob.vx = finite_field(o, "vx", where, 0.0);
    ob.vy = finite_field(o, "vy", where, 0.0);
    ob.bounce = field<bool>(o, "bounce", where, false);
    // run directories written before obstacles had shapes hold circles only
    const auto shape = field<std::string>(o, "shape", where, std::string("circle"));
    if (shape == "circle") {
      ob.shape = ShapeKind::Circle;
    } else if (shape == "polygon") {
      ob.shape = ShapeKind::Polygon;
    } else if (shape == "wall") {
      ob.shape = ShapeKind::Wall;
    } else {
      throw RunReadError(where + ".shape must be circle, polygon or wall (got '" + shape + "')");
    }
    if (ob.shape != ShapeKind::Polygon && !(ob.radius > 0.0)) throw RunReadError(where + ".radius must be > 0");
    if (ob.shape != ShapeKind::Circle) ob.points = read_points(o, "points", where);
    if (ob.shape == ShapeKind::Polygon && ob.points.size() < 3) throw RunReadError(where + ".points: a polygon needs 3 or more");
    if (ob.shape == ShapeKind::Wall && ob.points.size() != 2) throw RunReadError(where + ".points: a wall has 2 ends");
    if (o.contains("waypoints")) {
      ob.waypoints = read_points(o, "waypoints", where);
      ob.path_speed = finite_field(o, "path_speed", where);
      ob.loop = field<bool>(o, "loop", where, false);
    }
    info.obstacles.push_back(ob);
  }
  const auto threats = field<json>(j, "threats", source);
  if (!threats.is_array()) throw RunReadError(source + ": threats must be an array");
  for (std::size_t i = 0; i < threats.size(); ++i) {
    const std::string where = source + ": threats[" + std::to_string(i) + "]";
    const json& t = threats[i];
    if (!t.is_object()) throw RunReadError(where + " must be an object");
    info.threats.push_back({finite_field(t, "x", where), finite_field(t, "y", where), finite_field(t, "appear_at_s", where, 0.0)});
  }
  return info;
}

RunRecord read_run_dir(const fs::path& dir, RunReadReport* report_out) {
  RunReadReport local;
  RunReadReport& report = report_out != nullptr ? *report_out : local;
  if (!fs::is_directory(dir)) throw RunReadError(dir.string() + ": not a directory");

  RunRecord run;
  run.info = parse_run_info(read_text(dir / "run_info.json"), (dir / "run_info.json").string());
  if (fs::exists(dir / "scenario.yaml")) run.info.scenario_text = read_text(dir / "scenario.yaml");

  bool has_status = false;
  read_trajectories(dir / "trajectories.csv", run, has_status);
  if (run.info.robot_ids.empty()) {
    std::set<std::uint32_t> ids;
    for (const auto& s : run.states) {
      for (const auto& r : s.robots) ids.insert(r.id);
    }
    run.info.robot_ids.assign(ids.begin(), ids.end());
  }

  if (fs::exists(dir / "events.csv")) {
    read_events(dir / "events.csv", run, report);
  } else {
    report.notes.push_back("events.csv absent: no events");
  }
  if (!has_status) rebuild_status(run);

  const bool any_moving = std::any_of(run.info.obstacles.begin(), run.info.obstacles.end(),
                                      [](const ObstacleInfo& o) { return moves(o); });
  if (fs::exists(dir / "obstacles.csv")) {
    read_obstacles(dir / "obstacles.csv", run);
  } else if (any_moving) {
    report.notes.push_back("obstacles.csv absent: moving obstacles drawn at constant velocity");
  }
  if (fs::exists(dir / "landscapes.jsonl")) read_landscapes(dir / "landscapes.jsonl", run);
  if (fs::exists(dir / "summary.json")) read_summary(dir / "summary.json", run, report);
  return run;
}

}  // namespace shoal::observer
