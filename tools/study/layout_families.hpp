#pragma once
// The generalization families: layouts unlike the paper's single one (a
// threat in a corner, 13 robots, a 70 m arena, open ground behind the
// swarm), each varying one thing a user would try, over a stated range:
//
//   threat-anywhere  the threat in a corner, beside a wall or near the centre
//   swarm-size       5 to 50 robots, the arena grown so they fit
//   arena-size       arenas of 50 to 150 m a side (width and height apart)
//   clutter          0 to 12 static obstacles anywhere in the arena
//   moving-bounce    2 to 4 moving obstacles that bounce off the walls
//   multi-threat     2 to 4 threats, all but the first appearing over time
//
// The value a family varies cycles with the seed (seed modulo the number of
// values), so any run of consecutive seeds as long as that cycle covers the
// whole range; everything else is drawn from the seeded stream. Every case
// passes check_case (case_validity.hpp) as the world loads it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "case_generator.hpp"

namespace shoal::study {

enum class ThreatPlace { Corner, Wall, Centre };
std::string_view to_string(ThreatPlace p);

/// What a case of a layout family looks like, before anything is placed.
struct LayoutSpec {
  double width = 70.0, height = 70.0;  ///< arena [m]
  int robots = 13;
  ThreatPlace threat = ThreatPlace::Corner;
  int static_obstacles = 3;            ///< across the swarm's way out, or anywhere (scattered)
  bool scattered = false;              ///< static obstacles anywhere in the arena
  int moving_obstacles = 0;            ///< all with bounce: true
  int threats = 1;                     ///< the first at t = 0, the others later
  double danger_radius = kCaseDangerRadius;  ///< the scenario's safe_distance [m]
  double t_max = 120.0;
};

/// True for the families this file generates.
bool is_layout_family(Family f);

/// The six layout families, in the order above.
std::vector<Family> layout_families();

/// One sentence on what a family's cases look like (any family), for reports.
std::string_view family_summary(Family f);

/// The spec of case `seed` of a layout family (deterministic).
LayoutSpec layout_spec(Family f, std::uint64_t seed);

/// The scenario YAML of case `seed` of a layout family.
/// @throws std::runtime_error when no valid case is found (not expected)
std::string generate_layout_case(Family f, std::uint64_t seed);

}  // namespace shoal::study
