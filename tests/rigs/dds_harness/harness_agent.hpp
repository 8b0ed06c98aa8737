#pragma once
// The harness's agent: reads only its own sensor topic, writes only its own
// cmd topic, answers each view on the DDS receive thread with a payload the
// size of shoal's Command. A repeated view (the world resent it) gets the
// same answer again; it announces itself with hellos until the first view.

#include <atomic>
#include <cstdint>

#include "harness_participant.hpp"

namespace shoal_harness {

struct AgentConfig {
  ParticipantConfig participant;
  std::uint32_t id = 1;
  std::size_t cmd_bytes = 80;  ///< serialized size of one command sample
};

/// @return 0 after the end marker, 1 when the world vanished, 130 when stopped
int run_agent(const AgentConfig& config, const std::atomic<bool>& stop);

}  // namespace shoal_harness
