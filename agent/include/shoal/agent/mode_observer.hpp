#pragma once
// What the mode machine needs from one view (ModeInputs), gathered from the
// robot's own senses: the threats it senses and remembers, and the modes its
// neighbours show now and showed at the previous step (tracked by marker id).

#include <cstdint>
#include <map>

#include "shoal/agent/mode_machine.hpp"
#include "shoal/agent/threat_memory.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent {

class ModeObserver {
 public:
  /// @param new_threat_in_range_only a threat is new only when it appears
  ///        within range (ThreatAppearance); otherwise any threat the robot
  ///        does not remember yet is new (the paper read literally)
  ModeObserver(double sensing_range, double merge_distance, bool new_threat_in_range_only);

  /// Remembers the view's threats and neighbour modes; @return the mode inputs.
  ModeInputs observe(const SensorView& view);

  const ThreatMemory& memory() const { return memory_; }

 private:
  ThreatMemory memory_;
  ThreatAppearance appearance_;
  bool in_range_only_;
  std::map<std::uint32_t, Mode> last_seen_modes_;  ///< what each tracked neighbour showed last step
};

}  // namespace shoal::agent
