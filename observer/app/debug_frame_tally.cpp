#include "debug_frame_tally.hpp"

#include <numeric>

#include <nlohmann/json.hpp>

namespace shoal::observer_app {

DebugFrameTally::DebugFrameTally(const std::vector<std::uint32_t>& robots) {
  for (const auto id : robots) seen_[id];
}

void DebugFrameTally::writer_matched(std::uint32_t robot) { seen_[robot].writer_matched = true; }

void DebugFrameTally::recorded(std::uint32_t robot, std::int64_t step) {
  Seen& s = seen_[robot];
  if (s.last && step > *s.last) s.gcd = std::gcd(s.gcd, step - *s.last);
  if (!s.first || step < *s.first) s.first = step;
  if (!s.last || step > *s.last) s.last = step;
  ++s.frames;
}

void DebugFrameTally::refused(std::uint32_t topic_robot) { ++seen_[topic_robot].refused; }

DebugFrameTally::Report DebugFrameTally::report(std::int64_t steps) const {
  Report r;
  std::int64_t g = 0;
  for (const auto& [id, s] : seen_) {
    g = std::gcd(g, s.gcd);
    // Frames are published on multiples of the period: a first step not on the grid narrows it.
    if (s.first && *s.first > 0) g = std::gcd(g, *s.first);
    r.any = r.any || s.writer_matched || s.frames > 0 || s.refused > 0;
  }
  if (g > 0) r.period = g;
  // An agent publishes once its map exists, which may be a few steps in (and
  // differs between robots): a robot's frames are due from its first recorded
  // frame on, and from the first any robot published for a robot with none.
  std::optional<std::int64_t> start;
  for (const auto& [id, s] : seen_) {
    if (s.first && (!start || *s.first < *start)) start = s.first;
  }
  for (const auto& [id, s] : seen_) {
    RobotFrames f;
    f.robot = id;
    f.writer_matched = s.writer_matched;
    f.frames = s.frames;
    f.refused = s.refused;
    f.first_step = s.first;
    f.last_step = s.last;
    const std::optional<std::int64_t> from = s.first ? s.first : start;
    if (r.period && from && steps > *from) {
      f.expected = (steps - 1 - *from) / *r.period + 1;
      f.missing = std::max<std::int64_t>(0, *f.expected - f.frames);
    }
    r.missing += f.missing;
    r.robots.push_back(f);
  }
  return r;
}

std::string to_json(const DebugFrameTally::Report& r) {
  const auto opt = [](const std::optional<std::int64_t>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
  };
  nlohmann::ordered_json j;
  j["schema"] = "shoal.debug_frames/1";
  j["complete"] = r.period.has_value() && r.missing == 0;
  j["period_steps"] = opt(r.period);
  j["missing"] = r.missing;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const auto& f : r.robots) {
    robots.push_back({{"robot", f.robot},
                      {"writer_matched", f.writer_matched},
                      {"frames", f.frames},
                      {"refused", f.refused},
                      {"first_step", opt(f.first_step)},
                      {"last_step", opt(f.last_step)},
                      {"expected", opt(f.expected)},
                      {"missing", f.missing}});
  }
  j["robots"] = std::move(robots);
  return j.dump(2) + "\n";
}

}  // namespace shoal::observer_app
