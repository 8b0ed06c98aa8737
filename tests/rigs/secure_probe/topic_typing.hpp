#pragma once
// Which type a probe endpoint uses on a topic and what it writes there. With the wire contract
// built (shoal::contract_wire), known shoal topics get the real type name, key kind and a well-formed
// sample; other topics get the probe's own string type.

#include "probe_options.hpp"
#include "raw_payload_type.hpp"

#include <string>

namespace shoal::probe {

struct TopicTyping {
  std::string type_name;
  bool keyed = false;
  RawSample sample;  ///< serialized payload the probe writes (holds the marker text when it can)
};

TopicTyping typing_for(const std::string& topic, const ProbeOptions& options);

/// Whether this build knows the wire types (else every topic uses the probe's string type).
bool has_wire_types();

}  // namespace shoal::probe
