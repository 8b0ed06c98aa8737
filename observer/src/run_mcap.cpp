#include "shoal/observer/run_mcap.hpp"

#include <cmath>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "shoal/contract/topics.hpp"
#include "shoal/observer/mcap_writer.hpp"
#include "shoal/observer/shoal_msgs.hpp"

#ifndef SHOAL_VERSION
#define SHOAL_VERSION "unknown"
#endif

namespace shoal::observer {

namespace {

using nlohmann::json;

constexpr const char* kFrame = "arena";

std::uint64_t nanoseconds(double t_s) { return t_s <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(t_s * 1e9)); }

json stamp(std::uint64_t ns) { return {{"sec", ns / 1000000000ULL}, {"nsec", ns % 1000000000ULL}}; }

json position(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

json rgba(double r, double g, double b, double a) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }

/// Rotation about +z by `yaw` (the arena is the x-y plane).
json pose(double x, double y, double z, double yaw = 0.0) {
  return {{"position", position(x, y, z)},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}};
}

json mode_colour(Mode m) {
  switch (m) {
    case Mode::Escape: return rgba(0.85, 0.33, 0.10, 1.0);
    case Mode::Follow: return rgba(0.13, 0.55, 0.13, 1.0);
    case Mode::Align: break;
  }
  return rgba(0.12, 0.47, 0.71, 1.0);
}

json entity(const std::string& id, std::uint64_t ns) {
  return {{"timestamp", stamp(ns)}, {"frame_id", kFrame}, {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}}, {"frame_locked", false}, {"metadata", json::array()}};
}

json cylinder(double x, double y, double diameter, double height, const json& colour) {
  return {{"pose", pose(x, y, height / 2)},
          {"size", position(diameter, diameter, height)},
          {"bottom_scale", 1.0}, {"top_scale", 1.0}, {"color", colour}};
}

/// The foxglove.SceneUpdate of one step: every entity is replaced by its id.
json scene_update(const RunInfo& info, const WorldState& s, std::uint64_t ns) {
  json entities = json::array();
  json arena = entity("arena", ns);
  arena["cubes"] = json::array({{{"pose", pose(info.arena.width / 2, info.arena.height / 2, -0.01)},
                                 {"size", position(info.arena.width, info.arena.height, 0.02)},
                                 {"color", rgba(0.5, 0.5, 0.5, 0.15)}}});
  entities.push_back(arena);

  const double diameter = info.robot_radius > 0 ? 2 * info.robot_radius : 0.5;
  for (const auto& r : s.robots) {
    json e = entity("robot_" + std::to_string(r.id), ns);
    json colour = mode_colour(r.mode);
    if (r.status == RobotStatus::Lost) colour = rgba(0.5, 0.5, 0.5, 0.6);
    e["spheres"] = json::array({{{"pose", pose(r.x, r.y, diameter / 2)},
                                 {"size", position(diameter, diameter, diameter)}, {"color", colour}}});
    e["arrows"] = json::array({{{"pose", pose(r.x, r.y, diameter / 2, r.heading)},
                                {"shaft_length", diameter}, {"shaft_diameter", diameter / 6},
                                {"head_length", diameter / 2}, {"head_diameter", diameter / 3},
                                {"color", colour}}});
    e["texts"] = json::array({{{"pose", pose(r.x, r.y, diameter * 1.5)}, {"billboard", true},
                               {"font_size", 12.0}, {"scale_invariant", true}, {"color", rgba(0, 0, 0, 1)},
                               {"text", std::to_string(r.id)}}});
    e["metadata"] = json::array({{{"key", "mode"}, {"value", std::string(to_string(r.mode))}},
                                 {{"key", "hierarchy"}, {"value", std::to_string(r.hierarchy)}}});
    entities.push_back(e);
  }

  std::map<std::uint32_t, std::pair<double, double>> moved;
  for (const auto& o : s.moving_obstacles) moved[o.index] = {o.x, o.y};
  for (std::size_t k = 0; k < info.obstacles.size(); ++k) {
    const auto& o = info.obstacles[k];
    const auto at = moved.find(static_cast<std::uint32_t>(k));
    const double x = at == moved.end() ? o.x : at->second.first;
    const double y = at == moved.end() ? o.y : at->second.second;
    json e = entity("obstacle_" + std::to_string(k), ns);
    e["cylinders"] = json::array({cylinder(x, y, 2 * o.radius, 1.0, rgba(0.35, 0.35, 0.35, 1.0))});
    entities.push_back(e);
  }

  for (std::size_t k = 0; k < info.threats.size(); ++k) {
    const auto& t = info.threats[k];
    if (t.appear_at_s > s.time_s + 1e-9) continue;
    json e = entity("threat_" + std::to_string(k), ns);
    e["cylinders"] = json::array({cylinder(t.x, t.y, 1.0, 1.0, rgba(0.8, 0.0, 0.0, 1.0)),
                                  cylinder(t.x, t.y, 2 * info.danger_radius, 0.02, rgba(0.8, 0.0, 0.0, 0.12))});
    entities.push_back(e);
  }
  // Threats not yet appeared are deleted, so seeking back in time hides them again.
  json deletions = json::array();
  for (std::size_t k = 0; k < info.threats.size(); ++k) {
    if (info.threats[k].appear_at_s > s.time_s + 1e-9) {
      deletions.push_back({{"timestamp", stamp(ns)}, {"type", 0}, {"id", "threat_" + std::to_string(k)}});
    }
  }
  return {{"deletions", deletions}, {"entities", entities}};
}

std::string base64(const std::uint8_t* p, std::size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = (std::uint32_t{p[i]} << 16) | (i + 1 < n ? std::uint32_t{p[i + 1]} << 8 : 0U) |
                            (i + 2 < n ? std::uint32_t{p[i + 2]} : 0U);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return out;
}

/// foxglove.Grid of one landscape: float64 cells, row-major by y, origin at the grid's corner.
json grid(const LandscapeFrame& f, std::uint64_t ns) {
  return {{"timestamp", stamp(ns)},
          {"frame_id", kFrame},
          {"pose", pose(f.origin_x, f.origin_y, 0.0)},
          {"column_count", f.width},
          {"cell_size", {{"x", f.cell_size}, {"y", f.cell_size}}},
          {"row_stride", f.width * 8},
          {"cell_stride", 8},
          {"fields", json::array({{{"name", "activity"}, {"offset", 0}, {"type", 8}}})},
          {"data", base64(reinterpret_cast<const std::uint8_t*>(f.activity.data()), f.activity.size() * 8)}};
}

// JSON Schemas of the Foxglove messages, with the fields written here (Foxglove
// recognises the message by the schema name).
const char* const kSceneUpdateSchema = R"({"title":"foxglove.SceneUpdate","type":"object","properties":{"deletions":{"type":"array","items":{"type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}},"type":{"type":"integer"},"id":{"type":"string"}}}},"entities":{"type":"array","items":{"type":"object","properties":{"timestamp":{"type":"object"},"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":{"type":"object"},"frame_locked":{"type":"boolean"},"metadata":{"type":"array"},"arrows":{"type":"array"},"cubes":{"type":"array"},"spheres":{"type":"array"},"cylinders":{"type":"array"},"texts":{"type":"array"}}}}}})";
const char* const kGridSchema = R"({"title":"foxglove.Grid","type":"object","properties":{"timestamp":{"type":"object"},"frame_id":{"type":"string"},"pose":{"type":"object"},"column_count":{"type":"integer"},"cell_size":{"type":"object"},"row_stride":{"type":"integer"},"cell_stride":{"type":"integer"},"fields":{"type":"array"},"data":{"type":"string","contentEncoding":"base64"}}})";

// What rosbag2 reads as a channel's offered QoS (rosbag2_storage_mcap reads the
// channel metadata "offered_qos_profiles" with rosbag2_storage's
// to_rclcpp_qos_vector): a YAML list of rmw QoS profiles, enums as rmw's
// integers (the form every rosbag2 since Foxy reads, newer ones detect it).
// The profile is shoal_record_writer of deploy/qos/shoal.xml, which every
// CDR topic here is published with: KEEP_ALL (history 2, depth 0), RELIABLE (1),
// TRANSIENT_LOCAL (1), liveliness AUTOMATIC (1), durations unspecified (0: rmw's default).
const char* const kRecordWriterQos =
    "- history: 2\n"
    "  depth: 0\n"
    "  reliability: 1\n"
    "  durability: 1\n"
    "  deadline:\n"
    "    sec: 0\n"
    "    nsec: 0\n"
    "  lifespan:\n"
    "    sec: 0\n"
    "    nsec: 0\n"
    "  liveliness: 1\n"
    "  liveliness_lease_duration:\n"
    "    sec: 0\n"
    "    nsec: 0\n"
    "  avoid_ros_namespace_conventions: false\n";

/// alpha_A the robot reported in `state`, NaN when it is not in it.
double alpha_in(const WorldState& state, std::uint32_t robot_id) {
  for (const auto& r : state.robots) {
    if (r.id == robot_id) return r.alpha_attraction;
  }
  return std::nan("");
}

}  // namespace

McapCounts write_run_mcap(const RunRecord& run, const std::filesystem::path& path) {
  McapWriter mcap(path, "", std::string("shoal ") + SHOAL_VERSION);
  auto cdr_channel = [&](const char* type, const std::string& topic) {
    const auto schema = mcap.add_schema(std::string("shoal_msgs/msg/") + type, "ros2msg",
                                        shoal_msgs::ros2msg_schema(type));
    return mcap.add_channel(schema, topic, "cdr", {{"offered_qos_profiles", kRecordWriterQos}});
  };
  McapCounts counts;
  auto put = [&](std::uint16_t channel, std::uint64_t ns, const std::vector<std::uint8_t>& bytes) {
    mcap.add_message(channel, ns, ns, bytes.data(), bytes.size());
    ++counts.messages;
  };
  auto put_json = [&](std::uint16_t channel, std::uint64_t ns, const json& j) {
    const std::string text = j.dump();
    mcap.add_message(channel, ns, ns, text.data(), text.size());
    ++counts.messages;
  };

  const auto run_channel = cdr_channel("RunInfo", topics::kRosRunInfo);
  const auto state_channel = cdr_channel("WorldState", topics::kRosWorldState);
  const auto scene_schema = mcap.add_schema("foxglove.SceneUpdate", "jsonschema", kSceneUpdateSchema);
  const auto scene_channel = mcap.add_channel(scene_schema, "/shoal/scene", "json");
  counts.channels = 3;

  // Debug channels, and the recorded landscapes by step, so messages go out in time order.
  struct Landscape {
    std::uint16_t debug_channel;
    std::uint16_t grid_channel;
    std::uint32_t robot_id;
    const LandscapeFrame* frame;
  };
  std::map<std::int64_t, std::vector<Landscape>> landscapes_by_step;
  if (!run.landscapes.empty()) {
    const auto debug_schema = mcap.add_schema("shoal_msgs/msg/DebugFrame", "ros2msg",
                                              shoal_msgs::ros2msg_schema("DebugFrame"));
    const auto grid_schema = mcap.add_schema("foxglove.Grid", "jsonschema", kGridSchema);
    for (const auto& [id, frames] : run.landscapes) {
      const std::string debug_topic = topics::ros_debug(id);
      const auto debug_channel = mcap.add_channel(debug_schema, debug_topic, "cdr", {{"offered_qos_profiles", kRecordWriterQos}});
      const std::string grid_topic = debug_topic.substr(0, debug_topic.rfind('/')) + "/landscape";
      const auto grid_channel = mcap.add_channel(grid_schema, grid_topic, "json");
      counts.channels += 2;
      for (const auto& f : frames) landscapes_by_step[f.step].push_back({debug_channel, grid_channel, id, &f});
    }
  }
  auto put_landscapes = [&](std::int64_t step, std::uint64_t ns, const WorldState* state) {
    const auto at = landscapes_by_step.find(step);
    if (at == landscapes_by_step.end()) return;
    for (const auto& l : at->second) {
      const double alpha = state ? alpha_in(*state, l.robot_id) : std::nan("");
      put(l.debug_channel, ns, shoal_msgs::cdr_debug_frame(l.robot_id, *l.frame, alpha));
      put_json(l.grid_channel, ns, grid(*l.frame, ns));
    }
    landscapes_by_step.erase(at);
  };

  put(run_channel, 0, shoal_msgs::cdr(run.info));
  for (const auto& s : run.states) {
    const auto ns = nanoseconds(s.time_s);
    put(state_channel, ns, shoal_msgs::cdr(s));
    put_json(scene_channel, ns, scene_update(run.info, s, ns));
    put_landscapes(s.step, ns, &s);
  }
  // Landscapes of steps with no recorded state (a run cut short): at step * dt.
  while (!landscapes_by_step.empty()) {
    const auto step = landscapes_by_step.begin()->first;
    put_landscapes(step, nanoseconds(static_cast<double>(step) * run.info.dt_s), nullptr);
  }
  mcap.finish();
  return counts;
}

}  // namespace shoal::observer
