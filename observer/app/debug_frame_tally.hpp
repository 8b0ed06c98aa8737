#pragma once
// Per robot: the debug frames the observer recorded and refused, and which
// it should have had, so a record with missing frames says so (debug_frames.json
// and a warning) instead of looking complete.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shoal::observer_app {

class DebugFrameTally {
 public:
  struct RobotFrames {
    std::uint32_t robot = 0;
    bool writer_matched = false;   ///< a debug writer of this robot was ever matched
    std::int64_t frames = 0;       ///< recorded
    std::int64_t refused = 0;      ///< arrived on its topic, not recorded
    std::optional<std::int64_t> first_step, last_step;
    std::optional<std::int64_t> expected;  ///< frames the run should have given (period known)
    std::int64_t missing = 0;      ///< expected - recorded (0 when unknown)
  };
  struct Report {
    std::optional<std::int64_t> period;  ///< steps between frames (gcd of the gaps seen)
    std::vector<RobotFrames> robots;
    std::int64_t missing = 0;            ///< over all robots
    bool any = false;                    ///< any debug writer matched or any frame arrived
  };

  explicit DebugFrameTally(const std::vector<std::uint32_t>& robots);

  void writer_matched(std::uint32_t robot);
  void recorded(std::uint32_t robot, std::int64_t step);
  void refused(std::uint32_t topic_robot);

  /// Frames a run of `steps` steps should have given: every period-th step up
  /// to steps - 1, from the robot's first recorded frame (a robot publishes
  /// once its map exists) or, for a robot with none, from the first any robot
  /// published. Frames lost before a robot's first one are not detected.
  Report report(std::int64_t steps) const;

 private:
  struct Seen {
    bool writer_matched = false;
    std::int64_t frames = 0, refused = 0;
    std::optional<std::int64_t> first, last;
    std::int64_t gcd = 0;  ///< of the gaps between its consecutive recorded steps
  };
  std::map<std::uint32_t, Seen> seen_;
};

/// debug_frames.json text.
std::string to_json(const DebugFrameTally::Report& r);

}  // namespace shoal::observer_app
