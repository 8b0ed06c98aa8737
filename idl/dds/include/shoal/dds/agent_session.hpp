#pragma once
// The life of a DDS agent process (shoal-agent and the fault agent), one
// explicit state instead of loose flags:
//
//   WaitingForWorld --first view--> Answering --end marker--> Ended      (exit 0)
//         |                             \------world left---> WorldLost  (exit 1)
//         |                        (with a world grace: only once it stayed away that long;
//         |                         a world matched again within it keeps the session Answering)
//         \--start timeout--> StartTimedOut (exit 1)
//   WaitingForWorld or Answering --refuse()--> Refused (exit 2: the first view
//                                  says the agent's parameters do not fit the world)
//   any state before the end --stop()--> Interrupted (exit 130)
//
// The first terminal state wins. Thread-safe: DDS callbacks report events,
// the main thread waits. No middleware: the DDS node translates its
// callbacks into these calls.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>

namespace shoal::dds {

class AgentSession {
 public:
  enum class State { WaitingForWorld, Answering, Ended, WorldLost, StartTimedOut, Interrupted, Refused };

  State state() const;
  /// The world's writer of this agent's sensor topic was matched at least once.
  bool world_seen() const;
  /// The exit code of a terminal state; nothing while the session runs.
  std::optional<int> exit_code() const;

  /// A view arrived. @return true for the first one (WaitingForWorld -> Answering)
  bool view_arrived();
  /// The end marker arrived: Ended.
  void end_marker_arrived();
  /// How long the world may stay away (its writer unmatched, e.g. a cut link
  /// whose lease ran out) before the session is WorldLost; zero: at once.
  void set_world_grace(std::chrono::duration<double> grace);
  /// The world matched this agent's sensor reader. @return how long it had
  /// been away when it came back within the grace, nothing otherwise
  std::optional<std::chrono::duration<double>> world_matched();
  /// The world's writer left while the session runs and a grace is set: the
  /// session waits for it (wait_until_over ends it once the grace is over).
  void world_absent();
  /// The world's writer left. @return true when that ends the session (the world had been seen
  /// and the session is not over yet): the caller may first take what is left in its reader (an
  /// end marker may wait there), then call world_lost().
  bool world_left() const;
  /// @return true when this made the session WorldLost (it was not over)
  bool world_lost();
  /// stop(): Interrupted, unless the session is already over.
  void interrupt();
  /// The agent will not run in this world (its parameters disagree with what
  /// the world enforces): Refused, unless the session is already over.
  void refuse();

  /// Calls `announce` (without the session's lock) every `period` while
  /// waiting for the first view; past `start_timeout` (zero: wait forever)
  /// the session becomes StartTimedOut. Returns once it is no longer waiting.
  void wait_for_first_view(std::chrono::duration<double> start_timeout, std::chrono::milliseconds period,
                           const std::function<void()>& announce);
  /// Blocks until a terminal state. @return its exit code
  int wait_until_over();

 private:
  bool over() const { return state_ != State::WaitingForWorld && state_ != State::Answering; }
  void become(State s);  ///< the caller holds mutex_

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  State state_ = State::WaitingForWorld;
  bool world_seen_ = false;
  std::chrono::duration<double> world_grace_{0.0};
  std::optional<std::chrono::steady_clock::time_point> world_absent_since_;
};

}  // namespace shoal::dds
