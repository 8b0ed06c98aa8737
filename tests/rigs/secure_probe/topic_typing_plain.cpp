// Topic typing without the wire contract: every topic carries the probe's string type.
#include "topic_typing.hpp"

namespace shoal::probe {

TopicTyping typing_for(const std::string&, const ProbeOptions& options) {
  return {options.type_name, options.keyed, cdr_string_payload(options.payload)};
}

bool has_wire_types() { return false; }

}  // namespace shoal::probe
