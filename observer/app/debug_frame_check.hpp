#pragma once
// What the observer accepts as a debug frame: one that names the robot whose
// topic it came on (access control lets agent N write only its own topic, but
// the id inside the message is the writer's word) and whose map is well formed
// and within limits::kMaxMapCells.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <shoal/wire/debug_frame.h>

#include "shoal/contract/wire_limits.hpp"

namespace shoal::observer_app {

/// Why a frame received on robot `topic_robot`'s debug topic is refused; none: accepted.
inline std::optional<std::string> refuse_debug_frame(const wire::DebugFrame& f, std::uint32_t topic_robot) {
  if (f.robot_id() != topic_robot) {
    return fmt::format("frame names robot {} on robot {}'s debug topic", f.robot_id(), topic_robot);
  }
  if (f.width() <= 0 || f.height() <= 0) return fmt::format("map of {} x {} cells", f.width(), f.height());
  const auto cells = static_cast<std::uint64_t>(f.width()) * static_cast<std::uint64_t>(f.height());
  if (cells > limits::kMaxMapCells) {
    return fmt::format("map of {} cells, more than the {} accepted", cells, limits::kMaxMapCells);
  }
  if (f.activity().size() != cells) {
    return fmt::format("{} activity values for a {} x {} map", f.activity().size(), f.width(), f.height());
  }
  if (!(std::isfinite(f.cell_size()) && f.cell_size() > 0.0) || !std::isfinite(f.origin_x()) ||
      !std::isfinite(f.origin_y())) {
    return std::string("cell size or origin not a finite positive geometry");
  }
  if (f.step() < 0) return fmt::format("step {}", f.step());
  return std::nullopt;
}

}  // namespace shoal::observer_app
