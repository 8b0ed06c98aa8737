#pragma once
// Every parameter of the algorithm, the paper's and the ones it leaves open.
// The initialisers below are the defaults; key, unit, range, kind and meaning
// of each are in the parameter registry (agent/src/param_registry.cpp), which
// a new member needs one line in (docs/parameters.md). Loaded once, validated
// once; no per-step state lives here.

#include <string>

#include "shoal/agent/baseline_params.hpp"
#include "shoal/agent/shoal_rules.hpp"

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
  bool float_local_maps = false;  ///< integrate maps of <= 1024 cells in float (numerics, open)
};

/// Virtual forces, eq. (12), (15), (16).
struct ForceParams {
  double C_A = 4.0;              ///< attractive force gain (open)
  double C_R = 2.0;              ///< repulsive force gain; also sets the Escape robot's speed, eq. (16), (26) (open)
  double desired_distance = 3.0; ///< R_d [m] (paper)
  double safe_distance = 35.0;   ///< d_s [m]: F_RT acts while the threat is nearer (open)
  double robot_obstacle_distance = 1.5;  ///< other robots this near are obstacles (-E) on the robot's own maps [m] (open)
  double escape_distance_per_robot = 0.5;  ///< rules.escape_distance_grows: d_s grows this much per robot of the swarm it has seen beyond escape_distance_swarm [m] (shoal)
  int escape_distance_swarm = 13;          ///< rules.escape_distance_grows: the swarm size d_s is meant for (shoal)
  double safe_ground_wall_margin = 8.0;    ///< rules.escape_to_safe_ground: safe ground keeps this far from the walls [m] (shoal)
  double safe_ground_reach_fraction = 0.9; ///< rules.escape_to_safe_ground: share of the farthest reachable distance when d_s is out of reach (shoal)
  int safe_ground_settle_iterations = 200; ///< rules.escape_to_safe_ground: extra integration steps of the arena map on the first Escape step (shoal)
  double escape_repulsion_weight = 0.5;    ///< rules.escape_keeps_distance: weight of an Escape robot's repulsion from close neighbours (shoal)
  double escape_course_half_angle = 30.0;  ///< rules.escape_towards_leader: safe ground within this angle of where its leaders were [deg] (shoal)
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
  ShoalRules rules;  ///< shoal's rules, each one switch; all off in the paper's method
  double threat_memory_merge = 1.0;  ///< sensed threats nearer than this to a remembered one are the same [m] (open)
  NovakParams novak;          ///< baseline "novak" (baseline_params.hpp)
  BerlingerParams berlinger;  ///< baseline "berlinger" (baseline_params.hpp)
};

/// The paper's method as written: every shoal rule off, and the open choices
/// read literally: Avr(i) over every robot in range (Algorithm 1), no robot
/// is an obstacle on a robot's own maps (eq. 10, 13 name robots only as +E
/// sources). The numeric parameters the paper gives keep their values.
AgentParams paper_params();

}  // namespace shoal::agent
