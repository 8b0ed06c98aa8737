#include "shoal/agent/adaptive_ratio.hpp"

#include <algorithm>

namespace shoal::agent {

double next_alpha_attraction(RatioRule rule, double alpha_A, const RatioInputs& in, double desired_distance,
                             double stride, double fixed_alpha_A) {
  double measure = in.average_distance;
  switch (rule) {
    case RatioRule::Fixed:
      return fixed_alpha_A;
    case RatioRule::Neurodynamic:
      measure += in.negative_activity;
      break;
    case RatioRule::DistanceOnly:
      break;
  }
  const double delta = measure > desired_distance ? stride : -stride;
  return std::clamp(alpha_A + delta, 0.0, 1.0);
}

}  // namespace shoal::agent
