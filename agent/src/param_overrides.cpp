#include "shoal/agent/param_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "shoal/agent/params_io.hpp"

namespace shoal::agent {

std::vector<ParamOverride> parse_overrides(const std::vector<std::string>& items) {
  std::vector<ParamOverride> out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw std::invalid_argument("--set " + item + ": expected key=value, e.g. binn.A=5");
    }
    out.push_back({item.substr(0, eq), item.substr(eq + 1)});
  }
  return out;
}

AgentParams apply_overrides(const AgentParams& base, const std::vector<ParamOverride>& overrides) {
  if (overrides.empty()) return base;
  // Round trip through the canonical YAML, so an override is checked exactly
  // like the same key in a params file (unknown keys, types, ranges).
  YAML::Node root = YAML::Load(to_canonical_yaml(base));
  for (const auto& o : overrides) {
    const auto dot = o.key.find('.');
    if (dot == std::string::npos) {
      root[o.key] = o.value;
    } else {
      root[o.key.substr(0, dot)][o.key.substr(dot + 1)] = o.value;
    }
  }
  YAML::Emitter emitter;
  emitter << root;
  try {
    return parse_params(emitter.c_str(), "--set");
  } catch (const ParamsError& e) {
    // "--set:<line of the generated YAML>: field: why" -> "--set field=value: field: why",
    // naming the one override the error is about when it names its field
    std::string why = e.what();
    if (const auto colon = why.find(": "); colon != std::string::npos) why = why.substr(colon + 2);
    std::string given;
    for (const auto& o : overrides) {
      if (o.key == e.field()) given = o.key + "=" + o.value;
    }
    if (given.empty()) {
      for (const auto& o : overrides) given += (given.empty() ? "" : " ") + o.key + "=" + o.value;
    }
    throw ParamsError("--set " + given + ": " + why);
  }
}

std::vector<ParamOverride> effective_overrides(const AgentParams& base, const std::vector<ParamOverride>& overrides) {
  std::vector<ParamOverride> out;
  const std::string base_sha = params_sha256(base);
  for (const auto& o : overrides) {
    if (params_sha256(apply_overrides(base, {o})) != base_sha) out.push_back(o);
  }
  return out;
}

std::string overrides_label(const std::vector<ParamOverride>& overrides) {
  std::string label;
  for (const auto& o : overrides) {
    if (!label.empty()) label += ',';
    label += o.key + '=' + o.value;
  }
  return label;
}

}  // namespace shoal::agent
