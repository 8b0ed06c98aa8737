#pragma once
// The two texts written from the parameter registry: deploy/params/default.yaml
// (`shoal-agent --print-params`) and docs/parameters.md
// (`shoal-agent --print-params-markdown`). A unit test keeps both committed
// files equal to what these functions write for AgentParams{}.

#include <string>

#include "shoal/agent/params.hpp"

namespace shoal::agent {

/// params.yaml with one comment per line: meaning [unit] (kind). Parsing it
/// gives `p` back.
std::string to_commented_yaml(const AgentParams& p);

/// The Markdown reference: one table per group (key, default, unit, range,
/// kind, meaning), the values taken from `p`.
std::string params_markdown(const AgentParams& p);

}  // namespace shoal::agent
