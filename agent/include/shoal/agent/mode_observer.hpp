#pragma once
// What the mode machine needs from one view (ModeInputs), gathered from the
// robot's own senses: the threats it senses and remembers, and the modes its
// neighbours show now and showed at the previous step (tracked by marker id).

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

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

  /// Whether a robot in the last observed view shows Escape and turned Escape
  /// later than `own_escape_step` (the step of the view in which this robot
  /// turned), as this robot saw it turn, or at the same step with a lower id
  /// than `own_id` (rules.newest_escape_leads). A robot first seen already in
  /// Escape after this robot turned may be older or newer: `yields_to(id)`
  /// decides (by default the lower id leads), by what both robots can tell alike.
  bool sees_newer_escape(std::int64_t own_escape_step, std::uint32_t own_id,
                         const std::function<bool(std::uint32_t)>& yields_to = {}) const;

  /// Where it saw a neighbour turn Follow -> Escape: a threat that robot
  /// sensed appearing lies within R_s of there (rules.flee_alarm_places).
  /// Places within the merge distance of one already remembered are one.
  const std::vector<SensedThreat>& alarm_places() const { return alarm_places_; }

 private:
  ThreatMemory memory_;
  ThreatAppearance appearance_;
  bool in_range_only_;
  std::map<std::uint32_t, Mode> last_seen_modes_;  ///< what each tracked neighbour showed last step
  /// The step each neighbour turned Escape, as first seen: a view at step k
  /// shows the mode of the command of step k - 1.
  struct EscapeSince {
    std::int64_t step;  ///< the step it turned Escape; not seen_turn: the last step before it was first seen in Escape
    bool seen_turn;     ///< the previous view showed it in another mode
  };
  std::map<std::uint32_t, EscapeSince> escape_since_;
  std::vector<std::uint32_t> escape_in_view_;  ///< Escape robots of the last view
  std::vector<SensedThreat> alarm_places_;
  double merge_distance_;
};

}  // namespace shoal::agent
