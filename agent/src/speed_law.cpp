#include "shoal/agent/speed_law.hpp"

#include <cmath>
#include <numbers>

namespace shoal::agent {

double speed_from_force(double force_magnitude, double max_speed) {
  return std::atan(force_magnitude) * (2.0 / std::numbers::pi) * max_speed;
}

}  // namespace shoal::agent
