#include "silence_watch.hpp"

#include <algorithm>

namespace shoal::world_app {

void SilenceWatch::views_sent(std::int64_t step, Clock::time_point at) {
  if (sent_at_.empty()) {
    first_step_ = step;
    for (auto& a : answered_) a = std::max(a, step - 1);  // nothing before the first view needs an answer
  }
  const std::int64_t slot = step - first_step_;
  if (slot < static_cast<std::int64_t>(sent_at_.size())) return;  // a step's views are sent once
  sent_at_.resize(static_cast<std::size_t>(slot) + 1, at);
}

void SilenceWatch::answered(std::size_t index, std::int64_t step) {
  answered_[index] = std::max(answered_[index], step);
}

SilenceWatch::Clock::duration SilenceWatch::silent_for(std::size_t index, Clock::time_point now) const {
  if (sent_at_.empty()) return Clock::duration::zero();
  const std::int64_t slot = answered_[index] + 1 - first_step_;
  if (slot < 0 || slot >= static_cast<std::int64_t>(sent_at_.size())) return Clock::duration::zero();
  return std::max(Clock::duration::zero(), now - sent_at_[static_cast<std::size_t>(slot)]);
}

}  // namespace shoal::world_app
