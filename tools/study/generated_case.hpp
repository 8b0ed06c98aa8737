#pragma once
// What both case generators (case_generator.cpp, layout_families.cpp) place
// and write: plain geometry, and the scenario YAML of a generated case.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shoal::study::generated {

struct Vec {
  double x, y;
};
double dist(Vec a, Vec b);

struct Shape {  // an obstacle as a generator places it: a box or a circle
  bool box;
  Vec c;          // centre
  double hx, hy;  // half sizes (box) or radius in hx (circle)
  Vec v{0, 0};
  double radius() const;
};

struct Threat {
  Vec p;
  double t;  ///< appears at [s]
  /// beside_swarm placement instead of p: {ahead, side} of the swarm when it appears [m]
  std::optional<Vec> beside = std::nullopt;
};

struct Case {
  std::vector<Vec> robots;
  std::vector<Threat> threats;
  std::vector<Shape> shapes;
  double t_max = 120.0;
};

/// The scenario-wide values of a generated case's YAML.
struct CaseHeader {
  std::string family;
  std::uint64_t seed = 0;
  std::string comment;  ///< extra "# ..." lines after the first, or empty
  double width = 70.0, height = 70.0;
  double danger_radius = 20.0;  ///< written as the scenario key safe_distance [m]
  double sensing_range = 8.0;
  double robot_radius = 0.2;
  bool moving_bounce = false;  ///< moving obstacles get `bounce: true`
};

/// The scenario YAML of `c` (name FAMILY-SEED, robots numbered from 1).
std::string case_yaml(const CaseHeader& h, const Case& c);

}  // namespace shoal::study::generated
