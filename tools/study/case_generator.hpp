#pragma once
// Seeded random cases for the three scenario families of Sec. IV (static
// obstacles, moving obstacles, new threats) and for the generalization
// families of layout_families.hpp. Every case is a complete scenario YAML,
// so it can be rerun alone by shoal-sim or distributed.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace shoal::study {

enum class Family { Static, Moving, NewThreats, ThreatAnywhere, SwarmSize, ArenaSize, Clutter, MovingBounce, MultiThreat };

std::optional<Family> family_from_string(std::string_view s);
std::string_view to_string(Family f);
/// Every family name, comma-separated, for help texts and errors.
std::string_view family_names();

/// Danger radius of every generated case [m] (the scenario's safe_distance):
/// the swarm has escaped when every robot is at least this far from every threat.
inline constexpr double kCaseDangerRadius = 20.0;

/// The scenario YAML of case `seed` of `family`. The same (family, seed)
/// always gives the same text.
std::string generate_case(Family family, std::uint64_t seed);

}  // namespace shoal::study
