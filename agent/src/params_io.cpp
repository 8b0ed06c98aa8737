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

#include "shoal/agent/param_registry.hpp"
#include "shoal/contract/input_text.hpp"

namespace shoal::agent {
namespace {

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

void check_range(const ParamField& f, double v, std::string_view where) {
  if (!std::isfinite(v)) fail(where, f.key, "must be a finite number");
  const ParamRange& r = f.range;
  const bool low_ok = r.open_lo ? v > r.lo : v >= r.lo;
  const bool high_ok = r.open_hi ? v < r.hi : v <= r.hi;
  if (!low_ok || !high_ok) fail(where, f.key, fmt::format("{} is outside {}", v, range_text(f)));
}

void read_field(const ParamField& f, const YAML::Node& node, std::string_view source) {
  const std::string where = location(source, node.Mark());
  if (!node.IsScalar()) fail(where, f.key, "must be a scalar");
  const std::string text = node.Scalar();
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, AlignBehaviour>) {
          if (text == "hold") *target = AlignBehaviour::Hold;
          else if (text == "separate") *target = AlignBehaviour::Separate;
          else fail(where, f.key, fmt::format("'{}' is not one of hold, separate", escaped(text)));
        } else if constexpr (std::is_same_v<T, bool>) {
          bool v = false;
          if (!YAML::convert<bool>::decode(node, v)) fail(where, f.key, fmt::format("'{}' is not true or false", escaped(text)));
          *target = v;
        } else if constexpr (std::is_same_v<T, int>) {
          int v = 0;
          if (!YAML::convert<int>::decode(node, v)) fail(where, f.key, fmt::format("'{}' is not an integer", escaped(text)));
          check_range(f, v, where);
          if (f.range.odd && v % 2 == 0) fail(where, f.key, fmt::format("{} must be odd", v));
          *target = v;
        } else {
          double v = 0;
          if (!YAML::convert<double>::decode(node, v)) fail(where, f.key, fmt::format("'{}' is not a number", escaped(text)));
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
  const auto all = param_fields(p);
  auto find = [&](const std::string& path) -> const ParamField* {
    for (const auto& f : all)
      if (f.key == path) return &f;
    return nullptr;
  };
  auto is_group = [&](const std::string& name) {
    for (const auto& f : all)
      if (f.key.rfind(name + ".", 0) == 0) return true;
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
        const ParamField* f = find(path);
        if (f == nullptr) {
          fail(location(source_name, inner.first.Mark()), key + "." + key_text(inner.first.Scalar()), "unknown parameter");
        }
        line_given[path] = line_of(inner.first.Mark());
        read_field(*f, inner.second, source_name);
      }
    } else if (const ParamField* f = find(key)) {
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
  for (const auto& f : param_fields(p)) {
    if (const auto* d = std::get_if<double*>(&f.target)) check_range(f, **d, source_name);
    if (const auto* i = std::get_if<int*>(&f.target)) {
      check_range(f, **i, source_name);
      if (f.range.odd && **i % 2 == 0) fail(source_name, f.key, fmt::format("{} must be odd", **i));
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
  for (const auto& f : param_fields(p)) {
    const auto dot = f.key.find('.');
    std::string key = f.key;
    if (dot != std::string::npos) {
      const std::string g = f.key.substr(0, dot);
      if (g != group) {
        out += g + ":\n";
        group = g;
      }
      key = "  " + f.key.substr(dot + 1);
    } else {
      group.clear();
    }
    out += fmt::format("{}: {}\n", key, value_text(f));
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
