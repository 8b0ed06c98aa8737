#pragma once
// Fuzz target: a controller of any method driven through a sequence of
// random SensorViews. Properties checked at every step (a violation aborts
// with a message, which libFuzzer and the replay runner report as a crash):
//   - no crash, no exception;
//   - the command is finite (heading, speed, alpha_A), answers the view's
//     robot and step, and alpha_A lies in [0, 1];
//   - every activity of the map the robot steers by lies in [-D, B].
// Input domain: what a world can send. The arena is fixed per run (5..150 m);
// the robot is in or near it; everything it senses lies within R_s (+2 m) of
// it, with any ids (its own and duplicates included), modes, hierarchy
// indices (INT32_MIN..MAX) and obstacle radii 0..50 m; steps go up by one or
// jump. Non-finite views are outside it (the world never sends one).

#include <cstddef>
#include <cstdint>

namespace shoal::fuzz {

int controller_target(const std::uint8_t* data, std::size_t size);

}  // namespace shoal::fuzz
