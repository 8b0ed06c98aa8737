#pragma once
// Whether the observer's record of the world's steps is whole, and when its
// link to the world was down. The world's record topics are reliable and
// transient-local: after a partition heals, the world's writer sends its
// history again, so the record normally catches up. This keeps it honest
// when it does not: duplicates (a history sent again from step 0) are
// dropped, a step that jumps ahead opens a gap, and a run that ends (or a
// world that never comes back) before the missing steps arrived leaves the
// gap in world_link.json and the record marked incomplete.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shoal::observer_app {

class RecordContinuity {
 public:
  /// Missing steps [from_step, to_step]; no to_step: up to the unknown end
  /// (the world was not heard again).
  struct Gap {
    std::int64_t from_step = 0;
    std::optional<std::int64_t> to_step;
  };
  /// A spell with the world's state writer unmatched (wall clock).
  struct Outage {
    std::string began_utc;                     ///< ISO 8601
    std::optional<double> away_s;              ///< nothing: never came back
    std::int64_t last_step_before = -1;        ///< the last step recorded when it began
    std::optional<std::int64_t> caught_up_at;  ///< the step recorded when its first new step after it came in
  };

  /// @return true when `step` is new and must be recorded; false for a repeat.
  bool accept(std::int64_t step);
  void link_down(std::string began_utc, double since_start_s);
  void link_up(double since_start_s);
  /// The last step the run had (its end marker); closes the record.
  void run_ended_at(std::int64_t steps);
  /// No end marker will come: the steps after the last recorded one are unknown.
  void world_not_heard_again();

  std::int64_t last_step() const { return last_step_; }
  std::int64_t duplicates() const { return duplicates_; }
  const std::vector<Gap>& gaps() const { return gaps_; }
  const std::vector<Outage>& outages() const { return outages_; }
  /// Anything worth a world_link.json: an outage, a gap or a repeat.
  bool anything_to_report() const { return !outages_.empty() || !gaps_.empty() || duplicates_ > 0; }
  bool complete() const { return gaps_.empty(); }

 private:
  std::int64_t last_step_ = -1;
  std::int64_t duplicates_ = 0;
  std::vector<Gap> gaps_;
  std::vector<Outage> outages_;
  std::optional<double> down_since_s_;
  bool awaiting_catch_up_ = false;
};

/// world_link.json (schema shoal.world_link/1): outages, gaps with their
/// simulated times (step x dt), repeats dropped, complete.
std::string to_json(const RecordContinuity& c, double dt_s);

}  // namespace shoal::observer_app
