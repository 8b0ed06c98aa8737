#pragma once
// Sizes a receiver accepts, checked on receipt (the IDL sequences are
// unbounded). A sample beyond them is dropped, counted and logged, never
// recorded or acted on.

#include <cstddef>

namespace shoal::limits {

/// Cells in one debug frame's activity array: a 1024 m x 1024 m arena at
/// 1 m cells (8 MiB of doubles). An agent does not publish a larger map.
inline constexpr std::size_t kMaxMapCells = std::size_t{1} << 20;
/// Entries of one sensor view: robots, obstacles and threats in range.
inline constexpr std::size_t kMaxViewRobots = 4096;
inline constexpr std::size_t kMaxViewObstacles = 65536;
inline constexpr std::size_t kMaxViewThreats = 1024;

}  // namespace shoal::limits
