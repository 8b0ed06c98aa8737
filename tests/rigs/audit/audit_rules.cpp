#include "audit_rules.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "shoal/contract/topics.hpp"
#include "shoal/dds/participant_names.hpp"

namespace shoal::audit {
namespace {

constexpr std::string_view kAuditParticipant = kAuditParticipantName;

/// Topic names of the endpoints, one entry per endpoint (duplicates kept).
std::multiset<std::string> topics_of(const std::map<std::string, DiscoveredEndpoint>& endpoints) {
  std::multiset<std::string> out;
  for (const auto& [guid, e] : endpoints) out.insert(e.topic);
  return out;
}

std::string describe(const std::multiset<std::string>& topics) {
  return topics.empty() ? "none" : fmt::format("{}", fmt::join(topics, ", "));
}

/// Violations when `actual` is not exactly `wanted` (each once).
void require_exactly(const std::string& who, const char* kind, const std::multiset<std::string>& actual,
                     const std::multiset<std::string>& wanted, std::vector<std::string>& out) {
  if (actual != wanted) {
    out.push_back(fmt::format("{}: {} are [{}], must be exactly [{}]", who, kind, describe(actual), describe(wanted)));
  }
}

std::multiset<std::string> agent_readers(std::uint32_t id) { return {topics::sensor(id)}; }

std::multiset<std::string> agent_writers(std::uint32_t id, const Expectation& e) {
  std::multiset<std::string> w{topics::command(id)};
  if (e.debug_agents.contains(id)) w.insert(topics::debug(id));
  return w;
}

std::multiset<std::string> world_writers(const Expectation& e) {
  std::multiset<std::string> w{topics::kWorldState, topics::kRunInfo, topics::kRunEnd};
  for (auto id : e.agents) w.insert(topics::sensor(id));
  return w;
}

std::multiset<std::string> world_readers(const Expectation& e) {
  std::multiset<std::string> r;
  for (auto id : e.agents) r.insert(topics::command(id));
  return r;
}

std::multiset<std::string> observer_readers(const Expectation& e) {
  std::multiset<std::string> r{topics::kWorldState, topics::kRunInfo, topics::kRunEnd};
  for (auto id : e.agents) r.insert(topics::debug(id));
  return r;
}

bool includes(const std::multiset<std::string>& have, const std::multiset<std::string>& need) {
  return std::includes(have.begin(), have.end(), need.begin(), need.end());
}

std::vector<const DiscoveredParticipant*> named(const std::vector<DiscoveredParticipant>& graph,
                                                const std::string& name) {
  std::vector<const DiscoveredParticipant*> out;
  for (const auto& p : graph) {
    if (p.name == name) out.push_back(&p);
  }
  return out;
}

}  // namespace

std::vector<std::string> check(const std::vector<DiscoveredParticipant>& graph, const Expectation& e) {
  std::vector<std::string> v;
  for (auto id : e.agents) {
    const auto found = named(graph, topics::agent_participant(id)).size();
    if (found != 1) v.push_back(fmt::format("{}: {} participant(s) found, expected 1", topics::agent_participant(id), found));
  }
  if (e.expect_world && named(graph, topics::kWorldParticipant).size() != 1) {
    v.push_back(fmt::format("{}: not exactly one participant", topics::kWorldParticipant));
  }
  if (e.expect_observer && named(graph, topics::kObserverParticipant).size() != 1) {
    v.push_back(fmt::format("{}: not exactly one participant", topics::kObserverParticipant));
  }
  for (const auto& p : graph) {
    const std::string who = fmt::format("{} [{}]", p.name.empty() ? "(unnamed)" : p.name, p.guid_prefix);
    const auto readers = topics_of(p.readers);
    const auto writers = topics_of(p.writers);
    if (const auto id = dds::agent_id_of_participant(p.name)) {
      require_exactly(who, "readers", readers, agent_readers(*id), v);
      require_exactly(who, "writers", writers, agent_writers(*id, e), v);
    } else if (p.name == topics::kWorldParticipant) {
      require_exactly(who, "readers", readers, world_readers(e), v);
      require_exactly(who, "writers", writers, world_writers(e), v);
    } else if (p.name == topics::kObserverParticipant) {
      // Passive, and it may read only the world's records and the debug topics.
      if (!writers.empty()) v.push_back(fmt::format("{}: writers [{}], must have none", who, describe(writers)));
      const auto allowed = observer_readers(e);
      for (const auto& t : readers) {
        if (!allowed.contains(t)) v.push_back(fmt::format("{}: reads {}, which it must not", who, t));
      }
    } else if (p.name == kAuditParticipant) {
      // Another audit: it may watch, never take part.
      if (!readers.empty() || !writers.empty()) {
        v.push_back(fmt::format("{}: an audit with endpoints (readers [{}], writers [{}])", who, describe(readers),
                                describe(writers)));
      }
    } else if (!e.allow_unknown) {
      v.push_back(fmt::format("{}: unknown participant (readers [{}], writers [{}])", who, describe(readers),
                              describe(writers)));
    }
  }
  return v;
}

bool complete(const std::vector<DiscoveredParticipant>& graph, const Expectation& e) {
  for (auto id : e.agents) {
    const auto found = named(graph, topics::agent_participant(id));
    if (found.empty()) return false;
    if (!includes(topics_of(found[0]->readers), agent_readers(id))) return false;
    if (!includes(topics_of(found[0]->writers), agent_writers(id, e))) return false;
  }
  if (e.expect_world) {
    const auto found = named(graph, topics::kWorldParticipant);
    if (found.empty() || !includes(topics_of(found[0]->writers), world_writers(e)) ||
        !includes(topics_of(found[0]->readers), world_readers(e))) {
      return false;
    }
  }
  if (e.expect_observer && named(graph, topics::kObserverParticipant).empty()) return false;
  return true;
}

}  // namespace shoal::audit
