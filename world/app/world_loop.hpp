#pragma once
// The world's time loops over DDS. Lock-step mirrors shoal-sim exactly
// (sense all, one command per robot, advance, publish), so both give the
// same trajectories; real time ticks on the wall clock.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent_inbox.hpp"
#include "shoal/world/world.hpp"
#include "world_bus.hpp"

namespace shoal::world_app {

struct LoopOptions {
  bool realtime = false;
  double rate = 1.0;             ///< real time: simulated seconds per wall-clock second
  double start_timeout_s = 30.0; ///< for every agent to announce itself
  double step_timeout_s = 5.0;   ///< silence after which an agent is declared lost
  RevocationWatch* revocations = nullptr;  ///< secure runs: the CRL, re-read while running
};

/// A robot refused for good because the CRL began to list its certificate.
struct AgentRevocation {
  std::uint32_t robot = 0;
  std::string subject;
  std::string serial;
  std::int64_t step = 0;       ///< the first step it no longer took part in
  double time_s = 0.0;         ///< simulated time of that step
  double detected_epoch_s = 0.0;  ///< system clock when the world read the CRL listing it
};

/// One spell of a robot declared lost, and its rejoin if its agent answered again.
struct AgentLoss {
  std::uint32_t robot = 0;
  std::int64_t lost_step = 0;
  double lost_time_s = 0.0;                   ///< simulated time of lost_step
  std::optional<std::int64_t> rejoined_step;  ///< none: still lost at the end
  std::optional<double> rejoined_time_s;
};

struct LoopResult {
  bool started = false;
  std::string reason;            ///< escaped, t_max, interrupted, start_timeout
  std::vector<std::uint32_t> missing_at_start;  ///< ids that never announced themselves
  std::string method;            ///< reported by the agents
  std::string params_sha256;
  std::int64_t steps = 0;
  double time_s = 0.0;
  std::int64_t stale_commands = 0;    ///< real time: applied although answering an older view
  std::int64_t missing_commands = 0;  ///< no command at all: the robot stood still
  std::int64_t late_commands = 0;     ///< lock-step: arrived after their step was closed
  std::int64_t resent_views = 0;      ///< lock-step: views sent again because the answer was late
  IgnoredCommands ignored;            ///< commands refused before they reached the world
  std::vector<AgentLoss> losses;      ///< every declared loss, in order, with its rejoin
  std::vector<std::uint32_t> lost_robots;  ///< still lost at the end (a rejoined robot is not)
  std::int64_t rejoins = 0;           ///< lost robots whose agent answered again
  std::vector<AgentRevocation> revocations;  ///< robots revoked while running, in order
  double start_wait_s = 0.0;     ///< wall time of the start barrier
  double run_wall_s = 0.0;       ///< wall time from step 0 to the last state
  double stepping_began_epoch_s = 0.0;  ///< system clock at step 0, to cut profiles to the steps
};

/// Runs the start barrier, the steps and the end markers (not the linger).
/// Returns early with reason "interrupted" once inbox.interrupt() was called.
LoopResult run_world(world::World& world, WorldBus& bus, AgentInbox& inbox, const LoopOptions& options);

}  // namespace shoal::world_app
