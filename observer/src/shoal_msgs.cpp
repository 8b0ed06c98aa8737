#include "shoal/observer/shoal_msgs.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <stdexcept>

#include "shoal/observer/cdr_writer.hpp"
#include "shoal/observer/generated/shoal_msgs.hpp"

namespace shoal::observer::shoal_msgs {

namespace {

const std::string kRule(80, '=');

// Field order below is the order of the .msg files (and of idl/*.idl); the
// layout tests compare these bytes with the DDS type support's.

void put(CdrWriter& w, const Arena& a) {
  w.f64(a.width);
  w.f64(a.height);
}

void put(CdrWriter& w, const RobotState& r) {
  w.u32(r.id);
  w.f64(r.x);
  w.f64(r.y);
  w.f64(r.heading);
  w.f64(r.speed);
  w.u32(static_cast<std::uint32_t>(r.mode));
  w.i32(r.hierarchy);
  w.f64(r.alpha_attraction);
  w.u32(static_cast<std::uint32_t>(r.status));
}

void put(CdrWriter& w, const ObstaclePosition& o) {
  w.u32(o.index);
  w.f64(o.x);
  w.f64(o.y);
}

void put(CdrWriter& w, const WorldEvent& e) {
  w.u32(static_cast<std::uint32_t>(e.kind));
  w.u32(e.robot_id);
  w.i64(e.other);
  w.string(e.detail);
}

void put(CdrWriter& w, const Vec2& v) {
  w.f64(v.x);
  w.f64(v.y);
}

template <class T>
void put_sequence(CdrWriter& w, const std::vector<T>& items);

void put(CdrWriter& w, const ObstacleInfo& o) {
  w.f64(o.x);
  w.f64(o.y);
  w.f64(o.radius);
  w.f64(o.vx);
  w.f64(o.vy);
  w.boolean(o.bounce);
  w.u32(static_cast<std::uint32_t>(o.shape));
  put_sequence(w, o.points);
  put_sequence(w, o.waypoints);
  w.f64(o.path_speed);
  w.boolean(o.loop);
}

void put(CdrWriter& w, const ThreatInfo& t) {
  w.f64(t.x);
  w.f64(t.y);
  w.f64(t.appear_at_s);
}

template <class T>
void put_sequence(CdrWriter& w, const std::vector<T>& items) {
  w.sequence_size(items.size());
  for (const auto& item : items) put(w, item);
}

/// name -> .msg text, from the embedded package.
std::map<std::string, std::string, std::less<>> definitions() {
  std::map<std::string, std::string, std::less<>> defs;
  const std::string_view all = assets::shoal_msgs();
  const std::string marker = kRule + "\nMSG: shoal_msgs/";
  std::size_t at = all.find(marker);
  while (at != std::string_view::npos) {
    const std::size_t name_start = at + marker.size();
    const std::size_t name_end = all.find('\n', name_start);
    if (name_end == std::string_view::npos) break;
    const std::size_t next = all.find(marker, name_end);
    const std::size_t body_end = next == std::string_view::npos ? all.size() : next;
    defs.emplace(std::string(all.substr(name_start, name_end - name_start)),
                 std::string(all.substr(name_end + 1, body_end - name_end - 1)));
    at = next;
  }
  return defs;
}

/// Message types a .msg text uses (same package: a type that starts upper-case), in order of use.
std::vector<std::string> used_types(const std::string& body) {
  std::vector<std::string> used;
  std::istringstream lines(body);
  std::string line;
  while (std::getline(lines, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::string type = line.substr(first, line.find_first_of(" \t", first) - first);
    type = type.substr(0, type.find('['));
    if (const auto slash = type.rfind('/'); slash != std::string::npos) type = type.substr(slash + 1);
    if (!type.empty() && std::isupper(static_cast<unsigned char>(type[0])) &&
        std::find(used.begin(), used.end(), type) == used.end()) {
      used.push_back(type);
    }
  }
  return used;
}

}  // namespace

std::vector<std::uint8_t> cdr(const WorldState& s) {
  CdrWriter w;
  w.i64(s.step);
  w.f64(s.time_s);
  put_sequence(w, s.robots);
  put_sequence(w, s.moving_obstacles);
  put_sequence(w, s.events);
  w.boolean(s.escaped);
  return w.take();
}

std::vector<std::uint8_t> cdr(const RunInfo& i) {
  CdrWriter w;
  w.string(i.scenario_name);
  w.string(i.scenario_text);
  w.u64(i.seed);
  put(w, i.arena);
  w.f64(i.dt_s);
  w.f64(i.t_max_s);
  w.f64(i.danger_radius);
  w.f64(i.sensing_range);
  w.f64(i.robot_radius);
  w.f64(i.max_speed);
  w.sequence_size(i.robot_ids.size());
  for (const auto id : i.robot_ids) w.u32(id);
  put_sequence(w, i.obstacles);
  put_sequence(w, i.threats);
  w.string(i.method);
  w.string(i.params_sha256);
  return w.take();
}

std::vector<std::uint8_t> cdr_debug_frame(std::uint32_t robot_id, const LandscapeFrame& f, double alpha_attraction) {
  CdrWriter w;
  w.u32(robot_id);
  w.i64(f.step);
  w.i32(f.width);
  w.i32(f.height);
  w.f64(f.origin_x);
  w.f64(f.origin_y);
  w.f64(f.cell_size);
  w.sequence_size(f.activity.size());
  for (const double a : f.activity) w.f64(a);
  w.f64(alpha_attraction);
  return w.take();
}

std::string ros2msg_schema(std::string_view type) {
  static const auto defs = definitions();
  const auto top = defs.find(type);
  if (top == defs.end()) throw std::invalid_argument("shoal_msgs defines no message " + std::string(type));
  std::string text = top->second;
  // Breadth-first over the types used, each written once.
  std::vector<std::string> queue = used_types(top->second);
  std::vector<std::string> written{std::string(type)};
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const std::string name = queue[k];
    if (std::find(written.begin(), written.end(), name) != written.end()) continue;
    const auto dep = defs.find(name);
    if (dep == defs.end()) throw std::invalid_argument("shoal_msgs/" + std::string(type) + " uses undefined " + name);
    written.push_back(name);
    if (!text.empty() && text.back() != '\n') text += '\n';
    text += kRule + "\nMSG: shoal_msgs/" + name + "\n" + dep->second;
    for (auto& more : used_types(dep->second)) queue.push_back(std::move(more));
  }
  return text;
}

}  // namespace shoal::observer::shoal_msgs
