#pragma once
// What discovery told us about one remote participant: its name and every
// endpoint it ever announced (kept after removal: the audit judges what a
// process created at any time, not only what is left at the end).

#include <map>
#include <string>
#include <vector>

namespace shoal::audit {

struct DiscoveredEndpoint {
  std::string topic;
  std::string type;
  bool removed = false;
};

struct DiscoveredParticipant {
  std::string name;
  std::string guid_prefix;
  bool removed = false;
  std::map<std::string, DiscoveredEndpoint> readers;  ///< by endpoint GUID
  std::map<std::string, DiscoveredEndpoint> writers;
};

}  // namespace shoal::audit
