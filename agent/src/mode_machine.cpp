#include "shoal/agent/mode_machine.hpp"

namespace shoal::agent {

Mode next_mode(Mode current, const ModeInputs& in, bool handoff_needs_no_threat) {
  switch (current) {
    case Mode::Align:
      if (in.senses_threat) return Mode::Escape;
      if (in.sees_escape || in.sees_follow) return Mode::Follow;
      return Mode::Align;
    case Mode::Follow:
      return in.senses_new_threat ? Mode::Escape : Mode::Follow;
    case Mode::Escape:
      // The hand-off needs an observed Follow->Escape switch: two robots that
      // both escaped from the start never yield to each other, so the swarm
      // is never left without an Escape robot.
      if (handoff_needs_no_threat && in.senses_threat) return Mode::Escape;
      return in.sees_new_escape ? Mode::Follow : Mode::Escape;
  }
  return current;
}

}  // namespace shoal::agent
