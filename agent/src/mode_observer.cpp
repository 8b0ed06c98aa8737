#include "shoal/agent/mode_observer.hpp"

#include <algorithm>
#include <cmath>

namespace shoal::agent {

ModeObserver::ModeObserver(double sensing_range, double merge_distance, bool new_threat_in_range_only)
    : memory_(merge_distance),
      appearance_(sensing_range, merge_distance),
      in_range_only_(new_threat_in_range_only),
      merge_distance_(merge_distance) {}

ModeInputs ModeObserver::observe(const SensorView& view) {
  ModeInputs in;
  in.senses_threat = !view.threats.empty();
  const bool unremembered = memory_.observe(view.threats);
  const bool appeared = appearance_.observe(view.self, view.threats);
  in.senses_new_threat = in_range_only_ ? appeared : unremembered;
  std::map<std::uint32_t, Mode> seen_modes;
  escape_in_view_.clear();
  for (const auto& r : view.robots) {
    if (r.mode == Mode::Escape) {
      escape_in_view_.push_back(r.id);
      // the turn is seen when the previous view showed it in another mode;
      // a robot first seen already in Escape turned at some step before
      const auto shown = last_seen_modes_.find(r.id);
      const bool seen_turn = shown != last_seen_modes_.end() && shown->second != Mode::Escape;
      escape_since_.try_emplace(r.id, EscapeSince{view.step - 1, seen_turn});
    } else {
      escape_since_.erase(r.id);  // a later Escape spell is a new one
    }
    in.sees_escape = in.sees_escape || r.mode == Mode::Escape;
    in.sees_follow = in.sees_follow || r.mode == Mode::Follow;
    const auto before = last_seen_modes_.find(r.id);
    if (before != last_seen_modes_.end() && before->second == Mode::Follow && r.mode == Mode::Escape) {
      in.sees_new_escape = true;
      const bool known = std::any_of(alarm_places_.begin(), alarm_places_.end(), [&](const SensedThreat& p) {
        return std::hypot(p.x - r.x, p.y - r.y) <= merge_distance_;
      });
      if (!known) alarm_places_.push_back(SensedThreat{r.x, r.y});
    }
    seen_modes.emplace(r.id, r.mode);
  }
  last_seen_modes_ = std::move(seen_modes);
  return in;
}

bool ModeObserver::sees_newer_escape(std::int64_t own_escape_step, std::uint32_t own_id,
                                     const std::function<bool(std::uint32_t)>& yields_to) const {
  for (const auto id : escape_in_view_) {
    const auto since = escape_since_.find(id);
    if (since == escape_since_.end()) continue;
    const EscapeSince& e = since->second;
    if (e.seen_turn) {
      if (e.step > own_escape_step || (e.step == own_escape_step && id < own_id)) return true;
    } else if (e.step >= own_escape_step) {
      // first seen in Escape after this robot turned: it may be older or newer
      if (yields_to ? yields_to(id) : id < own_id) return true;
    }
  }
  return false;
}

}  // namespace shoal::agent
