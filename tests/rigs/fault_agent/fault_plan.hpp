#pragma once
// What a faulty or hostile agent sends in answer to one view: the honest
// command of the real controller, corrupted by one fault. Kept apart from DDS
// so that each fault's messages can be checked without a run.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <shoal/wire/command.h>

#include "shoal/contract/command.hpp"

namespace shoal::fault_agent {

enum class Fault {
  NanHeading,      ///< heading NaN: the world rejects it (zero speed)
  InfSpeed,        ///< speed +inf: rejected
  NanAlpha,        ///< alpha_A NaN: rejected
  OversizedSpeed,  ///< speed 1e6 m/s: clamped to V_max
  NegativeSpeed,   ///< speed -5 m/s: clamped to 0
  BadMode,         ///< a mode outside the IDL enumeration: rejected
  FutureStep,      ///< first a command for step k+1 at full speed, then the honest one: the first is ignored
  PastStep,        ///< the honest command, then one for step k-1 at full speed: ignored
  ForeignId,       ///< first a command naming robot 999 (outside the scenario), then the honest one
  OtherRobotId,    ///< first a command naming another robot of the scenario, then the honest one
  HugeSample,      ///< the honest command padded with a 200 kB string: the world reads it as any other
  Late,            ///< the honest command stamped with step k-1, as if it came one tick late (real time: stale)
};

/// Names as --faults takes them, in Fault order.
std::string_view to_string(Fault f);
std::optional<Fault> fault_from_string(std::string_view name);
/// Every fault name, comma-separated, for help texts.
std::string fault_names();

/// Fault injected at `step` (nullopt: answer honestly). Faults are taken in
/// turn on every `every`-th step from `from_step` on.
std::optional<Fault> fault_at(std::int64_t step, const std::vector<Fault>& faults, std::int64_t every,
                              std::int64_t from_step);

/// The commands to write, in order, for the honest answer `honest` to view
/// `step` under `fault` (nullopt: just the honest one).
/// `other_robot` is a robot id of the scenario that is not this one.
std::vector<wire::Command> answers(const Command& honest, std::optional<Fault> fault, double max_speed,
                                   std::uint32_t other_robot);

/// The impostor's answer: full speed straight along +x with the view's step
/// and this robot's id, whatever the robot senses.
wire::Command impostor_answer(std::uint32_t robot_id, std::int64_t step, double max_speed);

}  // namespace shoal::fault_agent
