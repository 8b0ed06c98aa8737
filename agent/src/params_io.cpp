#include "shoal/agent/params_io.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "shoal/contract/input_text.hpp"

namespace shoal::agent {
namespace {

// One parameter: its YAML path, where it lives, and its allowed range.
struct Field {
  std::string path;  // "group.key" or "key"
  std::variant<double*, int*, bool*, AlignBehaviour*> target;
  double lo, hi;      // allowed range (inclusive unless open_lo/open_hi)
  bool open_lo = false;
  bool open_hi = false;
  bool odd = false;   // ints that must be odd
};

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Field> fields(AgentParams& p) {
  auto& b = p.binn;
  auto& f = p.forces;
  auto& a = p.adaptive;
  auto& n = p.novak;
  auto& g = p.berlinger;
  std::vector<Field> out{
      {"binn.A", &b.A, 0, kInf, true},
      {"binn.B", &b.B, 0, kInf, true},
      {"binn.D", &b.D, 0, kInf, true},
      {"binn.mu", &b.mu, 0, kInf, true},
      {"binn.beta", &b.beta, 0, 1},
      {"binn.sigma", &b.sigma, -kInf, 0},
      {"binn.E", &b.E, 0, kInf, true},
      {"binn.cell_size", &b.cell_size, 0, kInf, true},
      {"binn.r0", &b.r0, 0, kInf, true},
      {"binn.dt", &b.dt, 0, 10, true},
      {"binn.iterations", &b.iterations, 1, 10000},
      {"binn.local_size", &b.local_size, 3, 401, false, false, true},
      {"forces.C_A", &f.C_A, 0, kInf, true},
      {"forces.C_R", &f.C_R, 0, kInf, true},
      {"forces.desired_distance", &f.desired_distance, 0, kInf, true},
      {"forces.safe_distance", &f.safe_distance, 0, kInf, true},
      {"forces.robot_obstacle_distance", &f.robot_obstacle_distance, 0, kInf},
      {"forces.escape_distance_per_robot", &f.escape_distance_per_robot, 0, kInf},
      {"forces.safe_ground_wall_margin", &f.safe_ground_wall_margin, 0, kInf},
      {"forces.safe_ground_reach_fraction", &f.safe_ground_reach_fraction, 0, 1, true},
      {"forces.safe_ground_settle_iterations", &f.safe_ground_settle_iterations, 0, 100000},
      {"forces.escape_repulsion_weight", &f.escape_repulsion_weight, 0, 1},
      {"forces.escape_course_half_angle", &f.escape_course_half_angle, 0, 180},
      {"adaptive.stride", &a.stride, 0, 1},
      {"adaptive.initial_alpha_A", &a.initial_alpha_A, 0, 1},
      {"adaptive.fixed_alpha_A", &a.fixed_alpha_A, 0, 1},
      {"adaptive.average_over", &a.average_over, 0, 10000},
      {"max_speed", &p.max_speed, 0, kInf, true},
      {"sensing_range", &p.sensing_range, 0, kInf, true},
      {"align", &p.align, 0, 0},
      {"threat_memory_merge", &p.threat_memory_merge, 0, kInf},
      // baselines (ranges and cross-field rules also in baseline_params.cpp)
      {"novak.cohesion_gain", &n.cohesion_gain, 0, kInf},
      {"novak.separation_gain", &n.separation_gain, 0, kInf},
      {"novak.alignment_gain", &n.alignment_gain, 0, kInf},
      {"novak.repulsion_gain", &n.repulsion_gain, 0, kInf},
      {"novak.repulsion_range", &n.repulsion_range, 0, kInf, true},
      {"novak.passive_aligns_with_escaping_only", &n.passive_aligns_with_escaping_only, 0, 0},
      {"novak.track_timeout_s", &n.track_timeout_s, 0, kInf, true},
      {"berlinger.escape_angle_deg", &g.escape_angle_deg, 0, 180, true},
      {"berlinger.require_threat_behind", &g.require_threat_behind, 0, 0},
      {"berlinger.escape_until_safe_distance", &g.escape_until_safe_distance, 0, 0},
      {"berlinger.threat_lost_timeout_s", &g.threat_lost_timeout_s, 0, kInf, true},
      {"berlinger.min_escape_time_s", &g.min_escape_time_s, 0, kInf},
      {"berlinger.regroup_distance_rd", &g.regroup_distance_rd, 0, kInf, true},
      {"berlinger.rejoin_distance_rd", &g.rejoin_distance_rd, 0, kInf, true},
      {"berlinger.aggregation_weight", &g.aggregation_weight, 0, 1},
      {"berlinger.lj_a", &g.lj_a, 0, kInf, true},
      {"berlinger.lj_b", &g.lj_b, 0, kInf, true},
      {"berlinger.lj_epsilon", &g.lj_epsilon, 0, kInf, true},
      {"berlinger.lj_gamma", &g.lj_gamma, 0, kInf, true},
      {"berlinger.lj_clip_ratio", &g.lj_clip_ratio, 1, kInf, true},
      {"berlinger.caudal_base_hz", &g.caudal_base_hz, 0, kInf, true},
      {"berlinger.caudal_gain_hz", &g.caudal_gain_hz, 0, kInf},
      {"berlinger.caudal_max_hz", &g.caudal_max_hz, 0, kInf, true},
      {"berlinger.caudal_range_deg", &g.caudal_range_deg, 0, 180, true},
      {"berlinger.recruit_by_mode", &g.recruit_by_mode, 0, 0},
      {"berlinger.escape_once_per_threat", &g.escape_once_per_threat, 0, 0},
      {"berlinger.threat_merge_distance", &g.threat_merge_distance, 0, kInf},
      {"berlinger.track_timeout_s", &g.track_timeout_s, 0, kInf, true},
  };
  // shoal's rules (shoal_rules.hpp): all false in the paper's method
  for (const auto& s : kRuleSwitches) out.push_back({std::string("rules.") + s.name, &(p.rules.*s.member), 0, 0});
  return out;
}

std::string range_text(const Field& f) {
  auto num = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{}", v); };
  return fmt::format("{}{}, {}{}", f.open_lo ? "(" : "[", num(f.lo), num(f.hi), f.open_hi ? ")" : "]");
}

using cli::escaped;
using cli::key_text;

// Lines are 1-based; yaml-cpp marks are 0-based and -1 for a node with no text.
int line_of(const YAML::Mark& m) { return std::max(0, m.line) + 1; }

std::string location(std::string_view source, const YAML::Mark& m) {
  return fmt::format("{}:{}", source, line_of(m));
}

[[noreturn]] void fail(std::string_view where, std::string_view field, std::string_view why) {
  throw ParamsError(std::string(where), std::string(field), std::string(why));
}

// A mapping's keys: scalars, each once (yaml-cpp keeps duplicated keys and
// answers lookups with the first, so a second value would be silently lost).
void check_keys(const YAML::Node& map, const std::string& group, std::string_view source) {
  std::set<std::string> keys;
  for (const auto& kv : map) {
    const std::string where = location(source, kv.first.Mark());
    if (!kv.first.IsScalar()) fail(where, group.empty() ? "(key)" : group + ".(key)", "must be a scalar");
    const std::string& key = kv.first.Scalar();
    const std::string path = group.empty() ? key_text(key) : group + "." + key_text(key);
    if (!keys.insert(key).second) fail(where, path, "duplicate key");
  }
}

void check_range(const Field& f, double v, std::string_view where) {
  if (!std::isfinite(v)) fail(where, f.path, "must be a finite number");
  const bool low_ok = f.open_lo ? v > f.lo : v >= f.lo;
  const bool high_ok = f.open_hi ? v < f.hi : v <= f.hi;
  if (!low_ok || !high_ok) fail(where, f.path, fmt::format("{} is outside {}", v, range_text(f)));
}

void read_field(const Field& f, const YAML::Node& node, std::string_view source) {
  const std::string where = location(source, node.Mark());
  if (!node.IsScalar()) fail(where, f.path, "must be a scalar");
  const std::string text = node.Scalar();
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, AlignBehaviour>) {
          if (text == "hold") *target = AlignBehaviour::Hold;
          else if (text == "separate") *target = AlignBehaviour::Separate;
          else fail(where, f.path, fmt::format("'{}' is not one of hold, separate", escaped(text)));
        } else if constexpr (std::is_same_v<T, bool>) {
          bool v = false;
          if (!YAML::convert<bool>::decode(node, v)) fail(where, f.path, fmt::format("'{}' is not true or false", escaped(text)));
          *target = v;
        } else if constexpr (std::is_same_v<T, int>) {
          int v = 0;
          if (!YAML::convert<int>::decode(node, v)) fail(where, f.path, fmt::format("'{}' is not an integer", escaped(text)));
          check_range(f, v, where);
          if (f.odd && v % 2 == 0) fail(where, f.path, fmt::format("{} must be odd", v));
          *target = v;
        } else {
          double v = 0;
          if (!YAML::convert<double>::decode(node, v)) fail(where, f.path, fmt::format("'{}' is not a number", escaped(text)));
          check_range(f, v, where);
          *target = v;
        }
      },
      f.target);
}

}  // namespace

AgentParams parse_params(std::string_view yaml_text, std::string_view source_name, const AgentParams& base) {
  AgentParams p = base;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    fail(location(source_name, e.mark), "(syntax)", escaped(e.msg));
  }
  if (root.IsNull()) {
    validate(p, source_name);
    return p;
  }
  if (!root.IsMap()) fail(location(source_name, root.Mark()), "(root)", "must be a mapping of parameter groups");
  check_keys(root, "", source_name);
  const auto all = fields(p);
  auto find = [&](const std::string& path) -> const Field* {
    for (const auto& f : all)
      if (f.path == path) return &f;
    return nullptr;
  };
  auto is_group = [&](const std::string& name) {
    for (const auto& f : all)
      if (f.path.rfind(name + ".", 0) == 0) return true;
    return false;
  };
  std::map<std::string, int> line_given;  // field or group -> its line, for checks on the whole struct
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const std::string where = location(source_name, kv.first.Mark());
    line_given[key] = line_of(kv.first.Mark());
    if (is_group(key)) {
      if (!kv.second.IsMap()) fail(where, key, "must be a mapping");
      check_keys(kv.second, key, source_name);
      for (const auto& inner : kv.second) {
        const std::string path = key + "." + inner.first.Scalar();
        const Field* f = find(path);
        if (f == nullptr) {
          fail(location(source_name, inner.first.Mark()), key + "." + key_text(inner.first.Scalar()), "unknown parameter");
        }
        line_given[path] = line_of(inner.first.Mark());
        read_field(*f, inner.second, source_name);
      }
    } else if (const Field* f = find(key)) {
      read_field(*f, kv.second, source_name);
    } else if (find("rules." + key) != nullptr) {
      fail(where, key_text(key), fmt::format("unknown parameter (shoal's rules are in the group rules: rules.{})", key_text(key)));
    } else {
      fail(where, key_text(key), "unknown parameter");
    }
  }
  try {
    validate(p, source_name);
  } catch (const ParamsError& e) {
    // A rule across fields: name the line of the field it blames (or of its
    // group when the field kept its default).
    if (e.field().empty()) throw;
    auto line = line_given.find(e.field());
    if (line == line_given.end()) line = line_given.find(e.field().substr(0, e.field().find('.')));
    fail(fmt::format("{}:{}", source_name, line == line_given.end() ? 1 : line->second), e.field(), e.reason());
  }
  return p;
}

AgentParams load_params(const std::filesystem::path& file, const AgentParams& base) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParamsError(fmt::format("{}: cannot be read", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_params(ss.str(), file.string(), base);
}

AgentParams paper_params() {
  AgentParams p;
  p.rules = ShoalRules::none();
  p.forces.robot_obstacle_distance = 0.0;
  p.adaptive.average_over = 0;
  return p;
}

void validate(const AgentParams& params, std::string_view source_name) {
  AgentParams p = params;
  for (const auto& f : fields(p)) {
    if (const auto* d = std::get_if<double*>(&f.target)) check_range(f, **d, source_name);
    if (const auto* i = std::get_if<int*>(&f.target)) {
      check_range(f, **i, source_name);
      if (f.odd && **i % 2 == 0) fail(source_name, f.path, fmt::format("{} must be odd", **i));
    }
  }
  p.novak.validate(source_name);
  p.berlinger.validate(source_name);
  const auto& b = p.binn;
  if (b.r0 < b.cell_size || b.r0 >= 2.0 * b.cell_size) {
    fail(source_name, "binn.r0",
         fmt::format("{} must lie in [cell_size, 2 cell_size) = [{}, {}): the network connects the 8 neighbours",
                     b.r0, b.cell_size, 2.0 * b.cell_size));
  }
}

std::string to_canonical_yaml(const AgentParams& params) {
  AgentParams p = params;
  std::string out = "# shoal agent parameters (canonical form)\n";
  std::string group;
  for (const auto& f : fields(p)) {
    const auto dot = f.path.find('.');
    std::string key = f.path;
    if (dot != std::string::npos) {
      const std::string g = f.path.substr(0, dot);
      if (g != group) {
        out += g + ":\n";
        group = g;
      }
      key = "  " + f.path.substr(dot + 1);
    } else {
      group.clear();
    }
    std::visit(
        [&](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, AlignBehaviour>) {
            out += fmt::format("{}: {}\n", key, *target == AlignBehaviour::Hold ? "hold" : "separate");
          } else if constexpr (std::is_same_v<T, bool>) {
            out += fmt::format("{}: {}\n", key, *target ? "true" : "false");
          } else {
            out += fmt::format("{}: {}\n", key, *target);
          }
        },
        f.target);
  }
  return out;
}

std::string params_sha256(const AgentParams& p) {
  const std::string text = to_canonical_yaml(p);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(text.data(), text.size(), digest, &len, EVP_sha256(), nullptr);
  std::string hex;
  for (unsigned int i = 0; i < len; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

}  // namespace shoal::agent
