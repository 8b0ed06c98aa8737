#pragma once
// The detail text of a ThreatAppeared event: "threat K at (X, Y)", K counted
// from 1, X and Y the shortest decimals that read back as the same doubles.
// The position is where the threat appeared (a beside_swarm threat has no
// position before), so a recorder takes it from here.

#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "shoal/contract/world_state.hpp"

namespace shoal {

inline std::string threat_appeared_detail(std::size_t index, double x, double y) {
  const auto number = [](double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  };
  return "threat " + std::to_string(index + 1) + " at (" + number(x) + ", " + number(y) + ")";
}

/// The position in a ThreatAppeared detail, if it has the form above.
inline std::optional<Vec2> threat_appeared_position(std::string_view detail) {
  const auto open = detail.find(" at (");
  if (detail.substr(0, 7) != "threat " || open == std::string_view::npos || !detail.ends_with(")")) return std::nullopt;
  const char* p = detail.data() + open + 5;
  const char* end = detail.data() + detail.size() - 1;
  Vec2 v;
  auto r = std::from_chars(p, end, v.x);
  if (r.ec != std::errc{} || end - r.ptr < 2 || r.ptr[0] != ',' || r.ptr[1] != ' ') return std::nullopt;
  r = std::from_chars(r.ptr + 2, end, v.y);
  if (r.ec != std::errc{} || r.ptr != end) return std::nullopt;
  return v;
}

}  // namespace shoal
