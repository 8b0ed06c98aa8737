#include "shoal/dds/agent_session.hpp"

#include "shoal/dds/exit_codes.hpp"

namespace shoal::dds {

AgentSession::State AgentSession::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

bool AgentSession::world_seen() const {
  std::lock_guard lock(mutex_);
  return world_seen_;
}

std::optional<int> AgentSession::exit_code() const {
  std::lock_guard lock(mutex_);
  switch (state_) {
    case State::WaitingForWorld:
    case State::Answering: return std::nullopt;
    case State::Ended: return kExitOk;
    case State::WorldLost:
    case State::StartTimedOut: return kExitFailure;
    case State::Interrupted: return kExitInterrupted;
    case State::Refused: return kExitUsage;
  }
  return kExitFailure;
}

void AgentSession::become(State s) {
  state_ = s;
  changed_.notify_all();
}

bool AgentSession::view_arrived() {
  std::lock_guard lock(mutex_);
  if (state_ != State::WaitingForWorld) return false;
  become(State::Answering);
  return true;
}

void AgentSession::end_marker_arrived() {
  std::lock_guard lock(mutex_);
  if (!over()) become(State::Ended);
}

void AgentSession::set_world_grace(std::chrono::duration<double> grace) {
  std::lock_guard lock(mutex_);
  world_grace_ = grace;
}

std::optional<std::chrono::duration<double>> AgentSession::world_matched() {
  std::lock_guard lock(mutex_);
  world_seen_ = true;
  if (!world_absent_since_) return std::nullopt;
  const std::chrono::duration<double> away = std::chrono::steady_clock::now() - *world_absent_since_;
  world_absent_since_.reset();
  changed_.notify_all();
  return away;
}

void AgentSession::world_absent() {
  std::lock_guard lock(mutex_);
  if (over() || world_absent_since_) return;
  world_absent_since_ = std::chrono::steady_clock::now();
  changed_.notify_all();
}

bool AgentSession::world_left() const {
  std::lock_guard lock(mutex_);
  return world_seen_ && !over();
}

bool AgentSession::world_lost() {
  std::lock_guard lock(mutex_);
  if (over()) return false;
  become(State::WorldLost);
  return true;
}

void AgentSession::interrupt() {
  std::lock_guard lock(mutex_);
  if (!over()) become(State::Interrupted);
}

void AgentSession::refuse() {
  std::lock_guard lock(mutex_);
  if (!over()) become(State::Refused);
}

void AgentSession::wait_for_first_view(std::chrono::duration<double> start_timeout, std::chrono::milliseconds period,
                                       const std::function<void()>& announce) {
  using Clock = std::chrono::steady_clock;
  const auto give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(start_timeout);
  std::unique_lock lock(mutex_);
  while (state_ == State::WaitingForWorld) {
    if (start_timeout.count() > 0 && Clock::now() >= give_up) {
      become(State::StartTimedOut);
      break;
    }
    lock.unlock();
    announce();
    lock.lock();
    changed_.wait_for(lock, period, [&] { return state_ != State::WaitingForWorld; });
  }
}

int AgentSession::wait_until_over() {
  {
    std::unique_lock lock(mutex_);
    while (!over()) {
      if (!world_absent_since_) {
        changed_.wait(lock, [&] { return over() || world_absent_since_.has_value(); });
        continue;
      }
      const auto give_up = *world_absent_since_ +
                           std::chrono::duration_cast<std::chrono::steady_clock::duration>(world_grace_);
      if (changed_.wait_until(lock, give_up, [&] { return over() || !world_absent_since_; })) continue;
      become(State::WorldLost);  // the world stayed away for the whole grace
    }
  }
  return *exit_code();
}

}  // namespace shoal::dds
