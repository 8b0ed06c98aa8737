#include "shoal/agent/mode_observer.hpp"

namespace shoal::agent {

ModeObserver::ModeObserver(double sensing_range, double merge_distance, bool new_threat_in_range_only)
    : memory_(merge_distance), appearance_(sensing_range, merge_distance), in_range_only_(new_threat_in_range_only) {}

ModeInputs ModeObserver::observe(const SensorView& view) {
  ModeInputs in;
  in.senses_threat = !view.threats.empty();
  const bool unremembered = memory_.observe(view.threats);
  const bool appeared = appearance_.observe(view.self, view.threats);
  in.senses_new_threat = in_range_only_ ? appeared : unremembered;
  std::map<std::uint32_t, Mode> seen_modes;
  for (const auto& r : view.robots) {
    in.sees_escape = in.sees_escape || r.mode == Mode::Escape;
    in.sees_follow = in.sees_follow || r.mode == Mode::Follow;
    const auto before = last_seen_modes_.find(r.id);
    if (before != last_seen_modes_.end() && before->second == Mode::Follow && r.mode == Mode::Escape) {
      in.sees_new_escape = true;
    }
    seen_modes.emplace(r.id, r.mode);
  }
  last_seen_modes_ = std::move(seen_modes);
  return in;
}

}  // namespace shoal::agent
