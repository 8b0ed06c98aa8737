#pragma once
// Parameters of the two standalone baselines (novak, berlinger). Each default names its
// source: "paper" = the baseline's own paper or code, "scaled" = a value of the
// baseline's code mapped to our units (one length scale, see below), "ours" =
// not published, chosen here and why. V_max, R_d and d_s are not repeated here:
// the controllers take them from AgentParams (max_speed, forces.desired_distance,
// forces.safe_distance), the same values every method runs with.
//
// Length scale for Berlinger: Blueswarm's LJ target distance 1.6 BL (BL = 160 mm,
// exp_LJpot.py) is mapped to R_d, so every Blueswarm length is given in units of
// R_d (x / 256 mm); with R_d = 3 m one Blueswarm millimetre is 11.72 mm here.

#include <string_view>

namespace shoal::agent {

/// Novák et al. 2021 (Bioinspir. Biomim. 17 016009): modified Boids in
/// Reynolds' steering form, v <- clip_Vmax(v + dt*a),
///   a = k_c (centroid - p) + k_s sum_{d_j < R_d} (p - p_j)/d_j^2 + k_a (v_nbrs - v)
///     + k_r sum_q max(0, 1 - d_q/range) (p - q)/|p - q|
/// where q runs over the threats (Active mode only, they are sensed only then)
/// and every obstacle (surface distance), the same law for both.
/// The paper's weights and radii are not public in any source we could read:
/// all gains are "ours". With k_s = k_c R_d^2 two robots settle at R_d
/// (cohesion k_c d balances separation k_s/d there); k_a = sqrt(2 k_c) would
/// damp that pair critically, 0.5 is just above it.
struct NovakParams {
  double cohesion_gain = 0.1;     ///< k_c [1/s^2] (ours)
  double separation_gain = 0.9;   ///< k_s [m^2/s^2] (ours: k_c * R_d^2 for R_d = 3 m)
  double alignment_gain = 0.5;    ///< k_a [1/s] (ours: just above critical damping of a pair)
  double repulsion_gain = 2.0;    ///< k_r [m/s^2], threat and obstacles alike (ours: 0 -> V_max in 0.7 s at the threat)
  double repulsion_range = 8.0;   ///< [m] where the escape term fades to zero (ours: R_s of the paper under study)
  /// Passive mode aligns with the escaping (Escape-mode) neighbours only; Normal
  /// mode with all. (ours: the stored abstract cuts off before the passive rule)
  bool passive_aligns_with_escaping_only = true;
  double track_timeout_s = 1.0;   ///< a neighbour unseen this long loses its velocity estimate [s] (ours)

  /// @throws ParamsError "source: novak.<field>: must be <range> (got v)"
  void validate(std::string_view source) const;
};

/// Berlinger et al. 2021: fountain evasion (fberlinger/bluesim
/// heap/fishfood/fountain.py) with Lennard-Jones aggregation (fberlinger/blueswarm
/// fishfood/exp_LJpot.py). No obstacle avoidance, as in the original.
struct BerlingerParams {
  double escape_angle_deg = 110.0;   ///< heading = threat bearing +/- this (paper: fountain.py, "110 /180*pi")
  /// Escape only when the threat is behind (|bearing| > 90 deg), as fountain.py
  /// does. Off by default: our robots start at rest with arbitrary headings, so
  /// the gate would blind half of them at random (ours; stronger, not weaker).
  bool require_threat_behind = false;
  /// Keep escaping from the remembered threat position after it leaves sensor
  /// range, until d_s from it, as the paper under study lets its own Escape
  /// robot do ("records the position of the threat"). fountain.py instead stops
  /// and waits for the predator (false). Default true (ours): with a static
  /// threat the literal fountain ends its escape at R_s and never reaches d_s,
  /// while Li & Yang report an escape time for it (87.2 s) and blame it on the
  /// constant angle kept to the threat.
  bool escape_until_safe_distance = true;
  double threat_lost_timeout_s = 2.0;  ///< unseen this long -> aggregate_and_turn (paper: "> 3" iterations at 2 Hz)
  double min_escape_time_s = 30.0;     ///< escape at least this long before regrouping (paper: "> 60" iterations at 2 Hz)
  double regroup_distance_rd = 1.953125;  ///< centroid nearer than this ends the escape [R_d] (scaled: 500 mm / 256 mm; 5.86 m at R_d = 3)
  double rejoin_distance_rd = 0.78125;    ///< centroid nearer than this ends aggregate_and_turn [R_d] (scaled: 200 mm / 256 mm; 2.34 m)
  double aggregation_weight = 0.5;     ///< a in phi = a*phi_centroid + (1-a)*(-angle_escape/2) (paper: fountain.py)
  double lj_a = 12.0;                  ///< repulsive exponent (paper: exp_LJpot.py)
  double lj_b = 6.0;                   ///< attractive exponent, a:b = 2:1 (paper: exp_LJpot.py)
  double lj_epsilon = 100.0;           ///< well depth (paper: exp_LJpot.py); sets the speed via caudal_gain
  double lj_gamma = 1.0;               ///< force gain (paper: exp_LJpot.py)
  double lj_clip_ratio = 2.25;         ///< r_const / r_target (paper: (1.6 BL + 2 BL) / 1.6 BL)
  double caudal_base_hz = 1.5;         ///< caudal frequency at zero LJ magnitude (paper: exp_LJpot.py home())
  double caudal_gain_hz = 1.0 / 250.0; ///< frequency per unit of LJ magnitude (paper: "1/250 * magnitude")
  double caudal_max_hz = 2.0;          ///< frequency cap = V_max (paper: "min(..., 2)")
  double caudal_range_deg = 35.0;      ///< LJ aggregation moves only if the turn is smaller (paper: "caudal_range = 35")
  /// Robots that see a neighbour in Escape or Follow mode aggregate (LJ);
  /// otherwise they stay at rest as in fountain.py's align (ours: the fountain
  /// has no rule for robots that cannot see the predator).
  bool recruit_by_mode = true;
  /// fountain.py escapes once ("I havent already done a previous escape
  /// maneuver"): a threat once escaped from never triggers again. Kept per
  /// threat so a new threat still does (paper; per-threat is ours).
  bool escape_once_per_threat = true;
  double threat_merge_distance = 1.0;  ///< sensed threats nearer than this are the same one [m] (ours)
  double track_timeout_s = 1.0;        ///< neighbour heading estimate timeout [s] (ours)

  /// @throws ParamsError "source: berlinger.<field>: must be <range> (got v)"
  void validate(std::string_view source) const;
};

}  // namespace shoal::agent
