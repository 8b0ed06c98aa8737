#pragma once
// How long a secure handshake may be pending before a process joins again as
// a new participant, by how often it already did. Fast DDS 2.9.1 can stall a
// handshake for good, so waiting is not enough; but every new participant
// handshakes with every secure peer again, and the replaced ones are kept
// (deleting them can deadlock), so on a loaded machine rejoins at a fixed
// 5 s could feed the very load that slowed the handshakes.

#include <algorithm>
#include <chrono>

namespace shoal::dds {

/// 5 s, then 10 s, 20 s, and 40 s from the fourth rejoin on.
constexpr std::chrono::seconds stall_wait_after(int rejoins) {
  constexpr std::chrono::seconds kFirst{5};
  constexpr int kMaxDoublings = 3;
  return kFirst * (1 << std::clamp(rejoins, 0, kMaxDoublings));
}

}  // namespace shoal::dds
