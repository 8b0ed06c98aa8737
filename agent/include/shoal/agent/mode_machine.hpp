#pragma once
// Mode transitions of Sec. III-A (Fig. 1):
//   Align  -> Escape  when the robot senses a threat;
//   Align  -> Follow  when it sees a neighbour in Escape or Follow mode;
//   Follow -> Escape  when it senses a new threat: one that appears within
//                     its sensing range (ThreatAppearance). A threat that was
//                     there before, which a follower comes near, does not make
//                     it the leader: only the first robot to detect a threat
//                     is aware of it and leads (Fig. 2);
//   Escape -> Follow  the hand-off: when it sees a neighbour switch from
//                     Follow to Escape (with rules.handoff_needs_no_threat:
//                     only while it senses no threat itself).
// Everything here is observable by the robot's own sensors.

#include "shoal/contract/mode.hpp"

namespace shoal::agent {

struct ModeInputs {
  bool senses_threat = false;       ///< a threat lies within R_s now
  bool senses_new_threat = false;   ///< one of them appeared within range since the last step
  bool sees_escape = false;         ///< a neighbour shows Escape
  bool sees_follow = false;         ///< a neighbour shows Follow
  bool sees_new_escape = false;     ///< a neighbour showed Follow last step and Escape now
};

/// @param handoff_needs_no_threat rules.handoff_needs_no_threat
Mode next_mode(Mode current, const ModeInputs& in, bool handoff_needs_no_threat = true);

}  // namespace shoal::agent
