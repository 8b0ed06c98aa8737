#pragma once
// eq. (26): a robot's speed from the magnitude of its resultant force.

namespace shoal::agent {

/// v = atan(|F|) * 2/pi * V_max, in [0, V_max).
double speed_from_force(double force_magnitude, double max_speed);

}  // namespace shoal::agent
