#pragma once
// What the world has heard from and about its agents, filled by the DDS
// receive threads and read by the world's loop. No DDS types: the adapter
// converts before it posts. Waits block on a condition variable (no polling).
//
// One writer per robot id: the first cmd writer heard for a robot owns it;
// every other writer's hellos and commands are refused (a second process with
// the same id, or an impostor). Ownership ends when the owner's writer goes
// away or the robot is declared lost, so a restarted agent can take over.

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "shoal/contract/command.hpp"
#include "shoal/contract/world_state.hpp"

namespace shoal::world_app {

/// The identity of one cmd writer (its DDS GUID).
using WriterId = std::array<std::uint8_t, 16>;
/// "01.0f.a3...|0.0.1.3" style text of a writer id, for messages.
std::string to_string(const WriterId& writer);

struct Hello {
  std::string method;
  std::string params_sha256;
  double sensing_range = 0.0;  ///< R_s in the agent's parameters [m]
  double max_speed = 0.0;      ///< V_max in the agent's parameters [m/s]
};

/// How a hello or command from some writer was taken.
enum class Admission {
  Owner,         ///< from the robot's owning writer
  Claimed,       ///< from a writer that just became the owner
  Refused,       ///< another writer owns the robot (or this one failed a rejoin)
  FirstRefusal,  ///< Refused, and the first time for this writer: say why
};

/// Counts of what the world ignored, for world.json.
struct IgnoredCommands {
  std::int64_t late = 0;           ///< lock-step: for a step already closed
  std::int64_t future_step = 0;    ///< for a step the world has not reached
  std::int64_t duplicate = 0;      ///< a second answer to the same step
  std::int64_t foreign_writer = 0; ///< from a writer that does not own the robot
  std::int64_t wrong_id = 0;       ///< naming another robot id than its topic's
  std::int64_t revoked = 0;        ///< for a robot whose certificate was revoked during the run
  std::int64_t foreign_identity = 0; ///< from a writer not authenticated with the robot's subject
};

class AgentInbox {
 public:
  using Clock = std::chrono::steady_clock;

  /// `robot_ids` in scenario order (index i speaks for robot_ids[i]).
  explicit AgentInbox(std::vector<std::uint32_t> robot_ids);

  // --- posted by the DDS adapter (any thread) ---
  Admission post_hello(std::size_t index, const WriterId& writer, Hello hello);
  /// The world's sensor writer for robot `index` matched (or lost) its reader.
  void post_sensor_matched(std::size_t index, bool matched);
  Admission post_command(std::size_t index, const WriterId& writer, const Command& command);
  /// A cmd writer of robot `index` is gone (unmatched): if it owned the robot,
  /// the robot has no owner now. @return true when it was the owner
  bool post_writer_gone(std::size_t index, const WriterId& writer);
  /// Wakes every wait; they return at once from now on.
  void interrupt();

  // --- used by the world's loop ---
  /// Blocks until every robot announced itself and its sensor reader matched.
  /// @return false on deadline or interrupt
  bool wait_until_ready(Clock::time_point deadline);
  /// Robots not (yet) ready, for the start-timeout message.
  std::vector<std::size_t> not_ready() const;
  std::vector<std::optional<Hello>> hellos() const;

  /// Lock-step: from now on answers to `step` are kept, and wait_for_answers
  /// waits for those of the robots flagged in `needed`. Call before sending
  /// the views, as answers can arrive before the last view is written.
  void expect(std::int64_t step, const std::vector<bool>& needed);
  /// @return true when every needed robot answered, false on deadline or interrupt
  bool wait_for_answers(Clock::time_point deadline);
  /// The answers to the expected step (nullopt: none), in robot order.
  std::vector<std::optional<Command>> take_answers();
  /// Needed robots that have not answered the expected step yet.
  std::vector<std::size_t> unanswered() const;

  /// Real-time: views of `step` go out now; commands for later steps are refused.
  void set_current_step(std::int64_t step);
  /// Real-time: the latest command of each robot's owner, whatever view it answered.
  std::vector<std::optional<Command>> latest() const;
  /// Sleeps until `deadline` unless interrupted. @return false if interrupted
  bool sleep_until(Clock::time_point deadline);

  /// The robot's certificate was revoked: from now on every writer's hellos
  /// and commands for it are refused (counted as `revoked`), for good.
  void revoke(std::size_t index);
  bool revoked(std::size_t index) const;
  /// A sample for robot `index` came from a writer whose GUID does not derive
  /// from the robot's certificate subject: refused, noted once per writer.
  void refuse_identity(std::size_t index, const WriterId& writer);

  /// The robot was declared lost: its owner (if any) no longer owns it, its
  /// latest command is dropped, and the next writer heard claims it.
  void release(std::size_t index);
  /// A writer claimed the robot after a release: the loop should wait for
  /// its answer at the next step (a rejoin).
  bool rejoin_pending(std::size_t index) const;
  /// The rejoin happened (the answer came) or failed (it did not: that writer
  /// may never claim this robot again, so a mute claimant cannot stall every step).
  void end_rejoin(std::size_t index, bool rejoined);

  bool interrupted() const;
  /// Commands that arrived for an older step than the expected one.
  std::int64_t late_commands() const;
  IgnoredCommands ignored() const;
  /// Commands and writers refused since the last call, as CommandRejected
  /// events for the state being published (the run's record says why).
  std::vector<WorldEvent> take_notices();

 private:
  struct Slot {
    std::optional<WriterId> owner;
    std::set<WriterId> refused;      ///< writers already told why (logged once)
    std::set<WriterId> banned;       ///< claimed after a release, then stayed silent
    bool rejoin_pending = false;
    bool revoked = false;
    std::optional<Hello> hello;
    bool sensor_matched = false;
    std::optional<Command> answer;   ///< lock-step answer to expected_step_
    std::optional<Command> latest;   ///< newest command of the owner
  };
  /// Decides whether `writer` may speak for robot `index`; caller holds mutex_.
  Admission admit_locked(std::size_t index, const WriterId& writer);
  bool ready_locked() const;

  const std::vector<std::uint32_t> robot_ids_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Slot> slots_;
  std::vector<bool> needed_;
  std::int64_t expected_step_ = -1;
  bool lockstep_ = false;          ///< expect() was called: answers are kept per step
  std::size_t missing_answers_ = 0;
  IgnoredCommands ignored_;
  std::vector<WorldEvent> notices_;
  bool interrupted_ = false;
};

}  // namespace shoal::world_app
