#pragma once
// `--set key=value` overrides of agent parameters (keys as in params.yaml,
// groups joined by a dot: binn.A=5, adaptive.stride=0.05).

#include <string>
#include <vector>

#include "shoal/agent/params.hpp"

namespace shoal::agent {

struct ParamOverride {
  std::string key;    ///< "binn.A" or "max_speed"
  std::string value;  ///< as written after '='
};

/// Parses "key=value" items.
/// @throws std::invalid_argument naming the item when it has no '=' or an empty key
std::vector<ParamOverride> parse_overrides(const std::vector<std::string>& items);

/// `base` with the overrides applied, validated like a params file.
/// @throws ParamsError for unknown keys or values out of range
AgentParams apply_overrides(const AgentParams& base, const std::vector<ParamOverride>& overrides);

/// The overrides that change `base` (an override equal to the base value is
/// dropped, so runs with and without it are recognised as the same run).
std::vector<ParamOverride> effective_overrides(const AgentParams& base, const std::vector<ParamOverride>& overrides);

/// "binn.A=5,binn.mu=0.5" (empty for none), e.g. shoal-study's runs.csv column and run directory suffix.
std::string overrides_label(const std::vector<ParamOverride>& overrides);

}  // namespace shoal::agent
