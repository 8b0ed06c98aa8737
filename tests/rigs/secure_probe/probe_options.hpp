#pragma once
// What one probe run does: which participant it builds and which endpoints it tries.

#include "shoal/security/security_files.hpp"

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shoal::probe {

enum class StopWhen {
  never,     ///< run for the whole duration (the answer "nothing happened" needs the full wait)
  matched,   ///< stop once every created endpoint has matched at least one remote endpoint
  received,  ///< stop once every reader got a sample holding the marker and every writer matched
};

struct ProbeOptions {
  std::uint32_t domain = 0;
  std::string participant_name = "shoal-secure-probe";
  std::optional<security::SecurityFiles> security;  ///< none: a plain participant
  bool access_control = true;                       ///< load the local Access-Permissions plugin
  std::vector<std::string> read_topics;
  std::vector<std::string> write_topics;
  std::string type_name = "shoal::probe::Blob";  ///< used for topics the wire contract does not name
  bool keyed = false;
  std::string payload = "shoal-secure-probe";  ///< text written into every sample
  /// Searched in received samples; unset: the payload; empty: every sample counts as marked.
  std::optional<std::string> marker;
  std::chrono::milliseconds duration{3000};
  std::chrono::milliseconds write_period{50};
  StopWhen stop_when = StopWhen::never;
  std::chrono::milliseconds linger{500};  ///< how long to go on once the stop condition holds
  /// When > 0 and stop_when is not never: a participant for which the stop condition does not hold
  /// after this long gets a new one beside it (fresh GUID, fresh handshakes; the old one stays,
  /// see ProbeRun::run).
  std::chrono::milliseconds retry_after{0};
  /// With retry_after: at most this many participants (0: no limit). Each one handshakes with
  /// every secure participant of the run, so an unbounded number slows everybody's start.
  int max_participants = 0;
};

}  // namespace shoal::probe
