#pragma once
// The harness's world: per agent one sensor writer and one cmd reader. After a
// start barrier (every agent said hello and its sensor reader matched) it runs
// `steps` lock-step rounds: a view to every agent, then wait for every
// agent's answer to that step, optionally resending views to agents that have
// not answered after `resend_after_s` (what best-effort samples need), then
// one state sample for the observer. Reports as one JSON object.

#include <atomic>
#include <cstdint>
#include <string>

#include "harness_participant.hpp"

namespace shoal_harness {

struct WorldConfig {
  ParticipantConfig participant;
  std::uint32_t agents = 13;
  std::uint32_t first_id = 1;
  std::int64_t steps = 1000;
  std::size_t view_bytes = 400;       ///< serialized size of one view sample
  std::size_t state_bytes = 900;      ///< serialized size of one state sample (0: no state topic)
  double start_timeout_s = 60.0;
  double step_timeout_s = 5.0;        ///< no answer for this long: the run fails
  double resend_after_s = 0.02;       ///< first resend (as shoal: 20 ms); 0: never
  std::string out_json;               ///< empty: stdout
};

/// @return 0 after all steps, 1 on a start or step timeout, 130 when stopped
int run_world(const WorldConfig& config, const std::atomic<bool>& stop);

}  // namespace shoal_harness
