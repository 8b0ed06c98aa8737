#pragma once
// The alpha_A / alpha_R ratio of eq. (24), alpha_A + alpha_R = 1, both in [0,1].
// Algorithm 1 (neurodynamics-based): stride Delta = +U when
//   Avr(i) + sum_l [x_l]-  >  R_d     (eq. 25), else -U,
// applied to alpha_A. Zhao et al. (2018) use Avr(i) alone; the ablation of
// Sec. IV-D-1 keeps the ratio fixed.

namespace shoal::agent {

enum class RatioRule { Neurodynamic, DistanceOnly, Fixed };

struct RatioInputs {
  double average_distance = 0.0;   ///< Avr(i): mean distance to the neighbours seen [m]
  double negative_activity = 0.0;  ///< sum over the 8 neighbour neurons of [x_l]-
};

/// Algorithm 1, lines 5-11. Where the paper would stop adapting once a weight
/// leaves [0,1] (line 5), we clamp to [0,1] and keep adapting.
double next_alpha_attraction(RatioRule rule, double alpha_A, const RatioInputs& in, double desired_distance,
                             double stride, double fixed_alpha_A);

}  // namespace shoal::agent
