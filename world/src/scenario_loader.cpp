#include "shoal/world/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "shoal/cli/input_text.hpp"
#include "shoal/world/random_placement.hpp"
#include "shoal/world/shape.hpp"

namespace shoal::world {
namespace {

constexpr std::size_t kMaxRobots = 10000;
constexpr std::size_t kMaxObstacles = 100000;
constexpr std::size_t kMaxPolygonVertices = 1000;
constexpr double kMaxSteps = 1e7;

// yaml-cpp marks are 0-based and -1 for a node with no text (an empty file).
int line_of(const YAML::Node& node) { return std::max(0, node.Mark().line) + 1; }

using cli::escaped;
using cli::key_text;

// Reads one YAML mapping, remembering the path for messages and refusing keys
// it was not asked for. yaml-cpp keeps every entry of a duplicated key and
// answers lookups with the first, so duplicates are refused here.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string path, std::string_view source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (!node_.IsMap()) fail_here(path_.empty() ? "(root)" : path_, "must be a mapping");
    std::set<std::string> keys;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) fail(kv.first, field("(key)"), "must be a scalar");
      if (!keys.insert(kv.first.Scalar()).second) fail(kv.first, field(kv.first.Scalar()), "duplicate key");
    }
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& why) const {
    throw ScenarioError(fmt::format("{}:{}: {}: {}", source_, line_of(at), field, why));
  }
  [[noreturn]] void fail_here(const std::string& field, const std::string& why) const { fail(node_, field, why); }

  std::string field(const std::string& key) const {
    return path_.empty() ? key_text(key) : path_ + "." + key_text(key);
  }
  bool has(const std::string& key) {
    seen_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  YAML::Node get(const std::string& key) {
    seen_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) fail_here(field(key), "is missing");
    return n;
  }

  double number(const std::string& key, std::optional<double> fallback = std::nullopt) {
    if (!has(key)) {
      if (fallback) return *fallback;
      fail_here(field(key), "is missing");
    }
    return as_number(get(key), field(key));
  }
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt) {
    const double v = number(key, fallback);
    if (!(v > 0.0)) fail(node_[key] ? node_[key] : node_, field(key), fmt::format("must be > 0 (got {})", v));
    return v;
  }
  double non_negative(const std::string& key, std::optional<double> fallback = std::nullopt) {
    const double v = number(key, fallback);
    if (!(v >= 0.0)) fail(node_[key] ? node_[key] : node_, field(key), fmt::format("must be >= 0 (got {})", v));
    return v;
  }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const YAML::Node n = get(key);
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(n, field(key), "must be true or false");
    return v;
  }
  std::string text(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    const YAML::Node n = get(key);
    if (!n.IsScalar()) fail(n, field(key), "must be a string");
    return n.Scalar();
  }
  std::array<double, 2> point(const std::string& key) {
    const YAML::Node n = get(key);
    return as_point(n, field(key));
  }
  std::array<double, 2> as_point(const YAML::Node& n, const std::string& f) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, f, "must be a pair [x, y]");
    return {as_number(n[0], f + "[0]"), as_number(n[1], f + "[1]")};
  }
  double as_number(const YAML::Node& n, const std::string& f) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, f, "must be a number");
    if (!std::isfinite(v)) fail(n, f, "must be finite");
    return v;
  }

  /// Refuses any key not read so far.
  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (!seen_.count(key)) fail(kv.first, field(key), "unknown key");
    }
  }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  std::string_view source() const { return source_; }

 private:
  YAML::Node node_;
  std::string path_;
  std::string_view source_;
  std::set<std::string> seen_;
};

// The exact shape, with its reference point at the centre of its bounding box.
ObstacleInfo centred(ShapeKind kind, double radius, const std::vector<Vec2>& world_points) {
  ObstacleInfo o;
  o.shape = kind;
  o.radius = radius;
  Shape placed{kind, radius, world_points};
  const Bounds b = bounds(placed);
  o.x = 0.5 * (b.min.x + b.max.x);
  o.y = 0.5 * (b.min.y + b.max.y);
  for (const Vec2& p : world_points) o.points.push_back({p.x - o.x, p.y - o.y});
  return o;
}

std::vector<Vec2> read_vertices(const Reader& r, const YAML::Node& list, const std::string& f) {
  if (!list.IsSequence() || list.size() < 3) r.fail(list, f, "must be a list of at least 3 points [x, y]");
  if (list.size() > kMaxPolygonVertices) r.fail(list, f, fmt::format("more than {} vertices", kMaxPolygonVertices));
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const auto p = r.as_point(list[k], fmt::format("{}[{}]", f, k));
    v.push_back({p[0], p[1]});
  }
  return v;
}

ObstacleInfo read_box(Reader& b) {
  if (b.has("min") || b.has("max")) {
    const auto lo = b.point("min"), hi = b.point("max");
    if (!(hi[0] > lo[0] && hi[1] > lo[1])) b.fail_here(b.field("max"), "must be greater than min in x and y");
    b.finish();
    return centred(ShapeKind::Polygon, 0.0, {{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}});
  }
  // a rotated box: centre, size, and the angle of its first side from +x [degrees]
  const auto c = b.point("center"), size = b.point("size");
  const double angle = b.number("angle", 0.0) * std::numbers::pi / 180.0;
  if (!(size[0] > 0.0 && size[1] > 0.0)) b.fail(b.node()["size"], b.field("size"), "must be > 0 in x and y");
  b.finish();
  const double ca = std::cos(angle), sa = std::sin(angle), hx = 0.5 * size[0], hy = 0.5 * size[1];
  std::vector<Vec2> v;
  for (const auto& [u, w] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}) {
    v.push_back({c[0] + u * ca - w * sa, c[1] + u * sa + w * ca});
  }
  return centred(ShapeKind::Polygon, 0.0, v);
}

ObstacleInfo read_polygon(Reader& p) {
  std::vector<Vec2> v = read_vertices(p, p.get("vertices"), p.field("vertices"));
  p.finish();
  if (!polygon_is_simple(v)) p.fail(p.node()["vertices"], p.field("vertices"), "edges cross or touch (not a simple polygon)");
  if (polygon_signed_area(v) < 0.0) std::reverse(v.begin(), v.end());  // stored counter-clockwise
  return centred(ShapeKind::Polygon, 0.0, v);
}

ObstacleInfo read_wall(Reader& w) {
  const auto a = w.point("from"), b = w.point("to");
  const double t = w.positive("thickness", 1.0);
  if (std::hypot(b[0] - a[0], b[1] - a[1]) <= 0.0) w.fail_here(w.field("to"), "must differ from 'from'");
  w.finish();
  return centred(ShapeKind::Wall, 0.5 * t, {{a[0], a[1]}, {b[0], b[1]}});
}

// How the loader names an obstacle in messages about robots placed inside it.
std::string describe(const ObstacleInfo& o, const std::string& kind) {
  if (o.shape == ShapeKind::Circle) return fmt::format("the circle at ({}, {}), radius {}", o.x, o.y, o.radius);
  if (o.shape == ShapeKind::Wall) {
    return fmt::format("the wall from ({}, {}) to ({}, {})", o.x + o.points[0].x, o.y + o.points[0].y,
                       o.x + o.points[1].x, o.y + o.points[1].y);
  }
  const Bounds b = bounds(shape_of(o));
  return fmt::format("the {} spanning ({}, {}) to ({}, {})", kind, b.min.x, b.min.y, b.max.x, b.max.y);
}

void read_path(Reader& o, ObstacleInfo& ob, const Scenario& s) {
  Reader p(o.get("path"), o.field("path"), o.source());
  const YAML::Node list = p.get("waypoints");
  const std::string f = p.field("waypoints");
  if (!list.IsSequence() || list.size() == 0) p.fail(list, f, "must be a non-empty list of points [x, y]");
  if (list.size() > kMaxPolygonVertices) p.fail(list, f, fmt::format("more than {} waypoints", kMaxPolygonVertices));
  for (std::size_t k = 0; k < list.size(); ++k) {
    const auto w = p.as_point(list[k], fmt::format("{}[{}]", f, k));
    if (w[0] < 0.0 || w[1] < 0.0 || w[0] > s.arena.width || w[1] > s.arena.height) {
      p.fail(list[k], fmt::format("{}[{}]", f, k), fmt::format("({}, {}) is outside the arena", w[0], w[1]));
    }
    ob.waypoints.push_back({w[0], w[1]});
  }
  ob.path_speed = p.positive("speed");
  ob.loop = p.boolean("loop", false);
  p.finish();
}

void read_obstacles(Reader& root, Scenario& s, std::string_view source, std::vector<std::string>& written) {
  if (!root.has("obstacles")) return;
  const YAML::Node list = root.get("obstacles");
  if (list.IsNull()) return;
  if (!list.IsSequence()) root.fail(list, "obstacles", "must be a list");
  if (list.size() > kMaxObstacles) root.fail(list, "obstacles", fmt::format("more than {} obstacles", kMaxObstacles));
  for (std::size_t i = 0; i < list.size(); ++i) {
    Reader o(list[i], fmt::format("obstacles[{}]", i), source);
    int shapes = 0;
    ObstacleInfo ob;
    std::string text;
    for (const char* kind : {"circle", "box", "polygon", "wall"}) {
      if (!o.has(kind)) continue;
      if (++shapes > 1) break;
      Reader r(o.get(kind), o.field(kind), source);
      if (std::string_view(kind) == "circle") {
        const auto ctr = r.point("center");
        ob.x = ctr[0];
        ob.y = ctr[1];
        ob.radius = r.positive("radius");
        r.finish();
      } else if (std::string_view(kind) == "box") {
        ob = read_box(r);
        text = "box";
      } else if (std::string_view(kind) == "polygon") {
        ob = read_polygon(r);
        text = "polygon";
      } else {
        ob = read_wall(r);
        text = "wall";
      }
    }
    if (shapes != 1) o.fail_here(o.path(), "needs exactly one of circle, box, polygon, wall");
    if (o.has("velocity")) {
      const auto v = o.point("velocity");
      ob.vx = v[0];
      ob.vy = v[1];
    }
    ob.bounce = o.boolean("bounce", false);
    if (o.has("path")) {
      if (o.has("velocity")) o.fail(o.node()["path"], o.field("path"), "cannot be combined with velocity");
      if (ob.bounce) o.fail(o.node()["path"], o.field("path"), "cannot be combined with bounce");
      read_path(o, ob, s);
    }
    o.finish();
    const Bounds b = bounds(shape_of(ob));
    if (b.max.x < 0.0 || b.max.y < 0.0 || b.min.x > s.arena.width || b.min.y > s.arena.height) {
      o.fail_here(o.path(), fmt::format("lies outside the arena (its bounding box is ({}, {}) to ({}, {}))", b.min.x,
                                        b.min.y, b.max.x, b.max.y));
    }
    written.push_back(describe(ob, text));
    s.obstacles.push_back(std::move(ob));
  }
}

void read_threats(Reader& root, Scenario& s, std::string_view source) {
  const YAML::Node list = root.get("threats");
  if (!list.IsSequence() || list.size() == 0) root.fail(list, "threats", "must be a non-empty list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    Reader t(list[i], fmt::format("threats[{}]", i), source);
    const double at = t.non_negative("appear_at", 0.0);
    if (at > s.t_max) t.fail(t.node()["appear_at"], t.field("appear_at"), fmt::format("{} s is after t_max", at));
    const bool fixed = t.has("position"), beside = t.has("beside_swarm");
    if (fixed == beside) t.fail_here(t.path(), "needs exactly one of position or beside_swarm");
    if (fixed) {
      const auto p = t.point("position");
      if (p[0] < 0.0 || p[1] < 0.0 || p[0] > s.arena.width || p[1] > s.arena.height) {
        t.fail(t.node()["position"], t.field("position"), fmt::format("({}, {}) is outside the arena", p[0], p[1]));
      }
      s.threats.push_back({p[0], p[1], at});
      s.threat_placements.emplace_back();
    } else {
      Reader b(t.get("beside_swarm"), t.field("beside_swarm"), source);
      BesideSwarm place;
      place.ahead = b.number("ahead", 0.0);
      place.side = b.number("side");
      place.course_window = b.positive("course_window", place.course_window);
      b.finish();
      s.threats.push_back({s.arena.width / 2.0, s.arena.height / 2.0, at});
      s.threat_placements.push_back(place);
    }
    t.finish();
  }
}

void check_robot_place(const Reader& r, const YAML::Node& at, const std::string& f, const Scenario& s,
                       const std::vector<std::string>& written, double x, double y) {
  const double rr = s.robot_radius;
  if (x < rr || y < rr || x > s.arena.width - rr || y > s.arena.height - rr) {
    r.fail(at, f, fmt::format("({}, {}) is outside the arena (robot radius {})", x, y, rr));
  }
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    if (disk_touches(shape_of(s.obstacles[k]), {x, y}, rr)) {
      r.fail(at, f, fmt::format("({}, {}) is inside obstacle {} ({})", x, y, k, written[k]));
    }
  }
}

void read_robots(Reader& root, Scenario& s, std::string_view source, const std::vector<std::string>& written) {
  const YAML::Node node = root.get("robots");
  if (node.IsSequence()) {
    if (node.size() == 0) root.fail(node, "robots", "must not be empty");
    if (node.size() > kMaxRobots) root.fail(node, "robots", fmt::format("more than {} robots", kMaxRobots));
    std::set<std::uint32_t> ids;
    for (std::size_t i = 0; i < node.size(); ++i) {
      Reader r(node[i], fmt::format("robots[{}]", i), source);
      const double idv = r.number("id");
      if (idv < 1 || idv > 1e9 || std::floor(idv) != idv) {
        r.fail(r.node()["id"], r.field("id"), "must be an integer in [1, 1e9]");
      }
      const auto id = static_cast<std::uint32_t>(idv);
      if (!ids.insert(id).second) r.fail(r.node()["id"], r.field("id"), fmt::format("duplicate id {}", id));
      const auto p = r.point("position");
      const double heading = r.number("heading", 0.0);
      check_robot_place(r, r.node()["position"], r.field("position"), s, written, p[0], p[1]);
      r.finish();
      s.robots.push_back({id, p[0], p[1], heading});
    }
  } else {
    Reader r(node, "robots", source);
    Reader g(r.get("random"), "robots.random", source);
    const double count = g.positive("count");
    if (std::floor(count) != count || count > static_cast<double>(kMaxRobots)) {
      g.fail(g.node()["count"], g.field("count"), fmt::format("must be an integer in [1, {}]", kMaxRobots));
    }
    Reader region(g.get("region"), g.field("region"), source);
    const auto lo = region.point("min"), hi = region.point("max");
    if (!(hi[0] > lo[0] && hi[1] > lo[1])) region.fail_here(region.field("max"), "must be greater than min");
    region.finish();
    PlacementRequest req;
    req.count = static_cast<std::size_t>(count);
    req.min = {lo[0], lo[1]};
    req.max = {hi[0], hi[1]};
    req.min_spacing = g.positive("min_spacing", 2.0 * s.robot_radius + 0.1);
    req.connected = g.boolean("connected", true);
    req.seed = s.seed;
    g.finish();
    r.finish();
    try {
      s.robots = place_robots(req, s);
    } catch (const std::runtime_error& e) {
      g.fail_here("robots.random", e.what());
    }
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < s.robots.size(); ++j) {
      const auto& a = s.robots[i];
      const auto& b = s.robots[j];
      if (std::hypot(a.x - b.x, a.y - b.y) < 2.0 * s.robot_radius) {
        root.fail(node, "robots", fmt::format("robots {} and {} overlap", a.id, b.id));
      }
    }
  }
  std::sort(s.robots.begin(), s.robots.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
}

}  // namespace

Scenario parse_scenario(std::string_view yaml_text, std::string_view source_name) {
  YAML::Node root_node;
  try {
    root_node = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(fmt::format("{}:{}: (syntax): {}", source_name, std::max(0, e.mark.line) + 1, escaped(e.msg)));
  }
  if (!root_node.IsMap()) {
    throw ScenarioError(fmt::format("{}:{}: (root): must be a mapping", source_name, line_of(root_node)));
  }
  Reader root(root_node, "", source_name);
  Scenario s;
  s.source_text = std::string(yaml_text);
  s.source_path = std::string(source_name);
  s.name = root.text("name", std::filesystem::path(source_name).stem().string());
  const double seed = root.non_negative("seed", 0.0);
  if (std::floor(seed) != seed || seed > 9e15) root.fail(root_node["seed"], "seed", "must be a non-negative integer");
  s.seed = static_cast<std::uint64_t>(seed);
  {
    Reader a(root.get("arena"), "arena", source_name);
    s.arena.width = a.positive("width");
    s.arena.height = a.positive("height");
    if (s.arena.width > 1e5 || s.arena.height > 1e5) a.fail_here("arena", "is larger than 1e5 m");
    a.finish();
  }
  s.dt = root.positive("dt", 0.1);
  s.t_max = root.positive("t_max", 120.0);
  if (s.t_max / s.dt > kMaxSteps) root.fail(root_node["t_max"], "t_max", "t_max/dt exceeds 1e7 steps");
  s.end_after_escape = root.non_negative("end_after_escape", 10.0);
  s.danger_radius = root.positive("safe_distance", 20.0);  // the key scenario files use
  s.sensing_range = root.positive("sensing_range", 8.0);
  s.robot_radius = root.positive("robot_radius", 0.2);
  s.max_speed = root.positive("max_speed", 1.4);
  root.positive("cell", 1.0);  // the old circle cell size: still accepted, no longer used (shapes are exact)
  if (2.0 * s.robot_radius >= std::min(s.arena.width, s.arena.height)) {
    root.fail(root_node["robot_radius"] ? root_node["robot_radius"] : root_node, "robot_radius",
              "robot does not fit in the arena");
  }
  std::vector<std::string> written;
  read_obstacles(root, s, source_name, written);
  read_threats(root, s, source_name);
  read_robots(root, s, source_name, written);
  root.finish();
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(fmt::format("{}: cannot be read", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), file.string());
}

}  // namespace shoal::world
