#pragma once
// The harness's observer: one reader of the world's state topic (the record
// profile, like shoal's observer), counting what arrives until the end marker.

#include <atomic>

#include "harness_participant.hpp"

namespace shoal_harness {

/// @return 0 after the end marker, 1 when the world vanished, 130 when stopped
int run_observer(const ParticipantConfig& config, const std::atomic<bool>& stop);

}  // namespace shoal_harness
