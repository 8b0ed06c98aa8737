#pragma once
// Real time: how long an agent has left the world's views unanswered.
// Silence counts from the first view the agent has not answered, so it starts
// only once the agent could answer: not before the first view went out (the
// world may take a while between its start barrier and its first views), and
// not while the world itself stalled between two ticks.

#include <chrono>
#include <cstdint>
#include <vector>

namespace shoal::world_app {

class SilenceWatch {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SilenceWatch(std::size_t agents) : answered_(agents, -1) {}

  /// Every agent's view of `step` went out by `at`. Steps come in increasing order.
  void views_sent(std::int64_t step, Clock::time_point at);
  /// Agent `index`'s latest command answers the view of `step` (older steps are ignored).
  void answered(std::size_t index, std::int64_t step);
  /// How long agent `index` has left views unanswered: from the first view
  /// after the last one it answered; zero while it has answered every view sent.
  Clock::duration silent_for(std::size_t index, Clock::time_point now) const;

 private:
  std::int64_t first_step_ = 0;           ///< the step of sent_at_[0]
  std::vector<Clock::time_point> sent_at_;  ///< per step since first_step_
  std::vector<std::int64_t> answered_;      ///< per agent: the newest step answered, -1: none
};

}  // namespace shoal::world_app
