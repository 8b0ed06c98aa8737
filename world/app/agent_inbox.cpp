#include "agent_inbox.hpp"

#include <fmt/format.h>

namespace shoal::world_app {
namespace {

// A flooding writer must not flood the record: at most this many notices
// between two published states (the counts in world.json stay exact).
constexpr std::size_t kMaxNotices = 64;

}  // namespace

std::string to_string(const WriterId& w) {
  std::string s;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i == 12) {
      s += '|';
    } else if (i > 0) {
      s += '.';
    }
    s += fmt::format("{:02x}", w[i]);
  }
  return s;
}

AgentInbox::AgentInbox(std::vector<std::uint32_t> robot_ids)
    : robot_ids_(std::move(robot_ids)), slots_(robot_ids_.size()), needed_(robot_ids_.size(), false) {}

Admission AgentInbox::admit_locked(std::size_t index, const WriterId& writer) {
  Slot& slot = slots_[index];
  if (slot.revoked) {
    ++ignored_.revoked;
    return Admission::Refused;
  }
  if (slot.owner == writer) return Admission::Owner;
  if (!slot.owner && !slot.banned.count(writer)) {
    // Claiming a robot someone owned before (it was released) is a rejoin.
    if (slot.hello || slot.latest) slot.rejoin_pending = true;
    slot.owner = writer;
    slot.refused.erase(writer);
    return Admission::Claimed;
  }
  ++ignored_.foreign_writer;
  if (!slot.refused.insert(writer).second) return Admission::Refused;
  const std::string why = slot.owner ? fmt::format("robot is driven by writer {}", to_string(*slot.owner))
                                     : "it claimed the robot once and did not answer";
  if (notices_.size() < kMaxNotices) {
    notices_.push_back({EventKind::CommandRejected, robot_ids_[index], expected_step_,
                        fmt::format("commands of writer {} refused: {} (one writer per robot id)", to_string(writer), why)});
  }
  return Admission::FirstRefusal;
}

Admission AgentInbox::post_hello(std::size_t index, const WriterId& writer, Hello hello) {
  std::lock_guard lock(mutex_);
  const Admission a = admit_locked(index, writer);
  if (a != Admission::Owner && a != Admission::Claimed) return a;
  const bool first = !slots_[index].hello;
  slots_[index].hello = std::move(hello);
  if (first || a == Admission::Claimed) changed_.notify_all();
  return a;
}

void AgentInbox::post_sensor_matched(std::size_t index, bool matched) {
  std::lock_guard lock(mutex_);
  slots_[index].sensor_matched = matched;
  changed_.notify_all();
}

Admission AgentInbox::post_command(std::size_t index, const WriterId& writer, const Command& command) {
  std::lock_guard lock(mutex_);
  const Admission a = admit_locked(index, writer);
  if (a != Admission::Owner && a != Admission::Claimed) return a;
  Slot& slot = slots_[index];
  if (command.robot_id != robot_ids_[index]) {
    // A robot speaks only for itself; an id outside the scenario is no exception.
    ++ignored_.wrong_id;
    if (notices_.size() < kMaxNotices) {
      notices_.push_back({EventKind::CommandRejected, robot_ids_[index], command.step,
                          fmt::format("command names robot {}: ignored", command.robot_id)});
    }
    return a;
  }
  if (expected_step_ >= 0 && command.step > expected_step_) {
    // No honest agent answers a view it has not been sent.
    ++ignored_.future_step;
    if (notices_.size() < kMaxNotices) {
      notices_.push_back({EventKind::CommandRejected, robot_ids_[index], command.step,
                          fmt::format("command for step {} at step {}: ignored", command.step, expected_step_)});
    }
    return a;
  }
  slot.latest = command;
  if (!lockstep_) return a;
  if (command.step < expected_step_) {
    ++ignored_.late;
    return a;
  }
  if (slot.answer) {
    ++ignored_.duplicate;
    return a;
  }
  slot.answer = command;
  if (needed_[index] && --missing_answers_ == 0) changed_.notify_all();
  return a;
}

void AgentInbox::set_current_step(std::int64_t step) {
  std::lock_guard lock(mutex_);
  expected_step_ = step;
}

bool AgentInbox::post_writer_gone(std::size_t index, const WriterId& writer) {
  std::lock_guard lock(mutex_);
  Slot& slot = slots_[index];
  slot.refused.erase(writer);
  if (slot.owner != writer) return false;
  slot.owner.reset();
  slot.latest.reset();
  changed_.notify_all();
  return true;
}

void AgentInbox::revoke(std::size_t index) {
  std::lock_guard lock(mutex_);
  Slot& slot = slots_[index];
  slot.revoked = true;
  slot.owner.reset();
  slot.latest.reset();
  slot.answer.reset();
  slot.rejoin_pending = false;
  if (notices_.size() < kMaxNotices) {
    notices_.push_back({EventKind::CommandRejected, robot_ids_[index], expected_step_,
                        "certificate revoked: every command for this robot is refused from now on"});
  }
}

bool AgentInbox::revoked(std::size_t index) const {
  std::lock_guard lock(mutex_);
  return slots_[index].revoked;
}

void AgentInbox::refuse_identity(std::size_t index, const WriterId& writer) {
  std::lock_guard lock(mutex_);
  ++ignored_.foreign_identity;
  if (!slots_[index].refused.insert(writer).second || notices_.size() >= kMaxNotices) return;
  notices_.push_back({EventKind::CommandRejected, robot_ids_[index], expected_step_,
                      fmt::format("commands of writer {} refused: its GUID does not derive from the robot's "
                                  "certificate subject (not authenticated as this robot)",
                                  to_string(writer))});
}

void AgentInbox::release(std::size_t index) {
  std::lock_guard lock(mutex_);
  Slot& slot = slots_[index];
  slot.owner.reset();
  slot.latest.reset();
  slot.answer.reset();
  slot.rejoin_pending = false;
}

bool AgentInbox::rejoin_pending(std::size_t index) const {
  std::lock_guard lock(mutex_);
  return slots_[index].rejoin_pending;
}

void AgentInbox::end_rejoin(std::size_t index, bool rejoined) {
  std::lock_guard lock(mutex_);
  Slot& slot = slots_[index];
  slot.rejoin_pending = false;
  if (!rejoined && slot.owner) {
    slot.banned.insert(*slot.owner);
    slot.owner.reset();
    slot.latest.reset();
  }
}

void AgentInbox::interrupt() {
  std::lock_guard lock(mutex_);
  interrupted_ = true;
  changed_.notify_all();
}

bool AgentInbox::ready_locked() const {
  for (const Slot& s : slots_) {
    if (!s.hello || !s.sensor_matched) return false;
  }
  return true;
}

bool AgentInbox::wait_until_ready(Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline, [&] { return interrupted_ || ready_locked(); });
  return !interrupted_ && ready_locked();
}

std::vector<std::size_t> AgentInbox::not_ready() const {
  std::lock_guard lock(mutex_);
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!slots_[i].hello || !slots_[i].sensor_matched) missing.push_back(i);
  }
  return missing;
}

std::vector<std::optional<Hello>> AgentInbox::hellos() const {
  std::lock_guard lock(mutex_);
  std::vector<std::optional<Hello>> out;
  out.reserve(slots_.size());
  for (const Slot& s : slots_) out.push_back(s.hello);
  return out;
}

void AgentInbox::expect(std::int64_t step, const std::vector<bool>& needed) {
  std::lock_guard lock(mutex_);
  lockstep_ = true;
  expected_step_ = step;
  needed_ = needed;
  missing_answers_ = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    slots_[i].answer.reset();
    if (needed_[i]) ++missing_answers_;
  }
}

bool AgentInbox::wait_for_answers(Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline, [&] { return interrupted_ || missing_answers_ == 0; });
  return !interrupted_ && missing_answers_ == 0;
}

std::vector<std::optional<Command>> AgentInbox::take_answers() {
  std::lock_guard lock(mutex_);
  std::vector<std::optional<Command>> out;
  out.reserve(slots_.size());
  for (Slot& s : slots_) {
    out.push_back(std::move(s.answer));
    s.answer.reset();
  }
  return out;
}

std::vector<std::size_t> AgentInbox::unanswered() const {
  std::lock_guard lock(mutex_);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (needed_[i] && !slots_[i].answer) out.push_back(i);
  }
  return out;
}

std::vector<std::optional<Command>> AgentInbox::latest() const {
  std::lock_guard lock(mutex_);
  std::vector<std::optional<Command>> out;
  out.reserve(slots_.size());
  for (const Slot& s : slots_) out.push_back(s.latest);
  return out;
}

bool AgentInbox::sleep_until(Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  return !changed_.wait_until(lock, deadline, [&] { return interrupted_; });
}

bool AgentInbox::interrupted() const {
  std::lock_guard lock(mutex_);
  return interrupted_;
}

std::int64_t AgentInbox::late_commands() const {
  std::lock_guard lock(mutex_);
  return ignored_.late;
}

IgnoredCommands AgentInbox::ignored() const {
  std::lock_guard lock(mutex_);
  return ignored_;
}

std::vector<WorldEvent> AgentInbox::take_notices() {
  std::lock_guard lock(mutex_);
  std::vector<WorldEvent> out;
  out.swap(notices_);
  return out;
}

}  // namespace shoal::world_app
