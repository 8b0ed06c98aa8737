#pragma once
// Every parameter of the algorithm, the paper's and the ones it leaves open,
// with documented defaults (README, "Parameters"). Loaded once, validated once;
// no per-step state lives here.

#include <string>

#include "shoal/agent/baseline_params.hpp"

namespace shoal::agent {

/// Shunting neurons and lateral connections, eq. (5)-(8).
struct BinnParams {
  double A = 15.0;            ///< passive decay rate (paper)
  double B = 1.0;             ///< upper bound of activity (paper)
  double D = 1.0;             ///< lower bound magnitude: activity in [-D, B] (paper)
  double mu = 1.0;            ///< lateral weight scale, w = mu/|kl| (paper)
  double beta = 1.0;          ///< inhibitory lateral scale, g = beta*w, in [0,1] (open)
  double sigma = -0.5;        ///< threshold of inhibitory lateral connections (paper)
  double E = 70.0;            ///< magnitude of external inputs (paper)
  double cell_size = 1.0;     ///< L_n [m] (paper)
  double r0 = 1.4142135623730951;  ///< receptive radius [m], sqrt(2) reaches diagonals (paper)
  double dt = 0.01;           ///< neural integration step [s] (open)
  int iterations = 10;        ///< integration steps per control step (open)
  int local_size = 17;        ///< side of a Follow robot's local map [cells], odd (open)
};

/// Virtual forces, eq. (12), (15), (16).
struct ForceParams {
  double C_A = 4.0;              ///< attractive force gain (open)
  double C_R = 2.0;              ///< repulsive force gain; also sets the Escape robot's speed, eq. (16), (26) (open)
  double desired_distance = 3.0; ///< R_d [m] (paper)
  double safe_distance = 35.0;   ///< d_s [m]: F_RT acts while the threat is nearer (open)
  double robot_obstacle_distance = 1.5;  ///< other robots this near are obstacles (-E) on the robot's own maps [m] (open)
};

/// Self-adaptive ratio, eq. (25) and Algorithm 1.
struct AdaptiveParams {
  double stride = 0.1;           ///< U, change of alpha_A per control step (open)
  double initial_alpha_A = 0.5;  ///< Algorithm 1, line 2 (paper)
  double fixed_alpha_A = 0.5;    ///< alpha_A of the fixed-ratio ablation (open)
  int average_over = 1;          ///< Avr(i) averages the distances to the k nearest neighbours seen; 0: all (open)
};

/// How a robot in Align mode moves before it is recruited (open).
enum class AlignBehaviour { Hold, Separate };

struct AgentParams {
  BinnParams binn;
  ForceParams forces;
  AdaptiveParams adaptive;
  double max_speed = 1.4;        ///< V_max in eq. (26) [m/s] (paper)
  double sensing_range = 8.0;    ///< R_s of the robot's own sensors, as the robot knows it [m] (paper)
  AlignBehaviour align = AlignBehaviour::Hold;
  /// A Follow robot that loses sight of every robot it follows heads for
  /// where it last saw one, until it sees one again or gets there (open).
  bool remember_target = true;
  /// With remember_target: a Follow robot that no longer sees a robot with an
  /// index lower than its own (its index would rise) is cut off from whom it
  /// followed: it heads for where it last saw one until it is within R_d of
  /// the place or sees a robot with an index lower than its own was; with only
  /// higher indices in sight it also keeps its index (open).
  bool search_when_cut_off = true;
  /// With remember_target: the pull toward a remembered place is C_A at full
  /// weight, not alpha_A * C_A. Algorithm 1 weighs attraction to neighbours
  /// against repulsion from them; a remembered place is no neighbour, and a
  /// follower close behind would otherwise cancel the pull (open).
  bool full_memory_pull = true;
  /// With remember_target: a Follow robot that reaches the remembered place
  /// and sees nobody to follow goes on once, R_s further, the way the robot it
  /// followed was moving when it last saw it (its velocity from successive
  /// sightings), before it counts itself lost (open).
  bool go_on_when_lost = true;
  /// The Escape robot's command neuron is never the neuron it came from while
  /// eq. (14) has another candidate: two neighbouring neurons that are each
  /// other's lowest would hold it between them (open).
  bool escape_no_return = true;
  /// Robots nearer than forces.robot_obstacle_distance are bodies (-E) on a
  /// Follow robot's repulsion map too, as on its attraction map and the
  /// Escape robot's map, instead of eq. (13)'s +E sources (open).
  bool repulsion_bodies = true;
  double threat_memory_merge = 1.0;  ///< sensed threats nearer than this to a remembered one are the same [m] (open)
  NovakParams novak;          ///< baseline "novak" (baseline_params.hpp)
  BerlingerParams berlinger;  ///< baseline "berlinger" (baseline_params.hpp)
};

}  // namespace shoal::agent
