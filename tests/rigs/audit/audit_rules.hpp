#pragma once
// The isolation rules of the design (docs/design.md), checked on a discovery graph:
// agent i has exactly one reader (rt/shoal/agent_i/sensor) and one writer
// (rt/shoal/agent_i/cmd), plus rt/shoal/agent_i/debug when it runs with --debug;
// the world reads only commands; the observer writes nothing. Pure: no DDS.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "discovered.hpp"

namespace shoal::audit {

/// The name shoal-audit joins a domain with; such participants must have no endpoint.
inline constexpr const char* kAuditParticipantName = "shoal-audit";

struct Expectation {
  std::vector<std::uint32_t> agents;     ///< ids that must be present
  std::set<std::uint32_t> debug_agents;  ///< ids that may (and must) have the debug writer
  bool expect_world = false;
  bool expect_observer = false;
  bool allow_unknown = false;            ///< participants with other names are not violations
};

/// One line per broken rule; empty when the graph complies.
std::vector<std::string> check(const std::vector<DiscoveredParticipant>& graph, const Expectation& expected);

/// True once every expected participant and every endpoint it must have was
/// discovered (the graph may still grow).
bool complete(const std::vector<DiscoveredParticipant>& graph, const Expectation& expected);

}  // namespace shoal::audit
