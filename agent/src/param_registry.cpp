#include "shoal/agent/param_registry.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace shoal::agent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The ranges the table below uses, by what they say.
constexpr ParamRange greater_than(double lo) { return {lo, kInf, true}; }    // (lo, inf]
constexpr ParamRange positive() { return greater_than(0); }
constexpr ParamRange non_negative() { return {0, kInf}; }                    // [0, inf)
constexpr ParamRange between(double lo, double hi) { return {lo, hi}; }      // [lo, hi]
constexpr ParamRange above_up_to(double lo, double hi) { return {lo, hi, true}; }  // (lo, hi]
constexpr ParamRange odd_between(double lo, double hi) { return {lo, hi, false, false, true}; }
constexpr ParamRange named() { return {}; }  // bools and the enum: their names are the range

constexpr ParamKind paper = ParamKind::Paper;
constexpr ParamKind open = ParamKind::Open;
constexpr ParamKind shoal = ParamKind::Shoal;
constexpr ParamKind baseline = ParamKind::Baseline;

constexpr ParamGroup kGroups[] = {
    {"binn", "shunting neurons and lateral connections, eq. (5)-(8)"},
    {"forces", "virtual forces, eq. (12), (15), (16)"},
    {"adaptive", "self-adaptive ratio, eq. (25) and Algorithm 1"},
    {"novak", "baseline novak: modified Boids (Novak et al. 2021)"},
    {"berlinger", "baseline berlinger: fountain evasion with Lennard-Jones aggregation (Berlinger et al. 2021)"},
    {"rules", "shoal's rules, each one switch: every one is false in the paper's method (deploy/params/paper.yaml)"},
};

}  // namespace

std::string_view to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::Paper: return "paper";
    case ParamKind::Open: return "open";
    case ParamKind::Shoal: return "shoal";
    case ParamKind::Baseline: return "baseline";
  }
  return "?";
}

std::span<const ParamGroup> param_groups() { return kGroups; }

// One line per parameter: key, member, range, unit, kind, meaning. A new
// parameter is one line in its group's block (the order is the file's and the
// digest's); its default is the member's initialiser in params.hpp.
std::vector<ParamField> param_fields(AgentParams& p) {
  auto& b = p.binn;
  auto& f = p.forces;
  auto& a = p.adaptive;
  auto& n = p.novak;
  auto& g = p.berlinger;
  std::vector<ParamField> out{
      {"binn.A", &b.A, positive(), "1/s", paper, "passive decay rate"},
      {"binn.B", &b.B, positive(), "", paper, "upper bound of activity"},
      {"binn.D", &b.D, positive(), "", paper, "lower bound magnitude: activity in [-D, B]"},
      {"binn.mu", &b.mu, positive(), "", paper, "lateral weight scale, w = mu/|kl|"},
      {"binn.beta", &b.beta, between(0, 1), "", open, "inhibitory lateral scale, g = beta*w"},
      {"binn.sigma", &b.sigma, between(-kInf, 0), "", paper, "threshold of inhibitory lateral connections"},
      {"binn.E", &b.E, positive(), "", paper, "magnitude of external inputs"},
      {"binn.cell_size", &b.cell_size, positive(), "m", paper, "L_n, the spacing of the neurons"},
      {"binn.r0", &b.r0, positive(), "m", paper, "receptive radius; sqrt(2) reaches the diagonals"},
      {"binn.dt", &b.dt, above_up_to(0, 10), "s", open, "neural integration step"},
      {"binn.iterations", &b.iterations, between(1, 10000), "", open, "neural integration steps per control step"},
      {"binn.local_size", &b.local_size, odd_between(3, 401), "cells", open, "side of a Follow robot's local maps"},
      {"binn.float_local_maps", &b.float_local_maps, named(), "", open, "numerics, not a method rule: integrate maps of at most 1024 cells (the local maps) in float, about 1.5x faster; changes trajectories within rounding; the arena map stays double"},
      {"forces.C_A", &f.C_A, positive(), "", open, "attractive force gain"},
      {"forces.C_R", &f.C_R, positive(), "", open, "repulsive force gain; also sets the Escape robot's speed, eq. (16), (26)"},
      {"forces.desired_distance", &f.desired_distance, positive(), "m", paper, "R_d, the distance kept to neighbours"},
      {"forces.safe_distance", &f.safe_distance, positive(), "m", open, "d_s of eq. (16): F_RT acts while the threat is nearer"},
      {"forces.robot_obstacle_distance", &f.robot_obstacle_distance, non_negative(), "m", open, "other robots this near are bodies (-E) on the robot's own maps"},
      {"forces.escape_distance_per_robot", &f.escape_distance_per_robot, non_negative(), "m", shoal, "rules.escape_distance_grows: d_s grows this much per robot of the swarm it has seen beyond escape_distance_swarm"},
      {"forces.escape_distance_swarm", &f.escape_distance_swarm, between(1, 100000), "", shoal, "rules.escape_distance_grows: the swarm size d_s is meant for (it has seen itself and the others)"},
      {"forces.safe_ground_wall_margin", &f.safe_ground_wall_margin, non_negative(), "m", shoal, "rules.escape_to_safe_ground: safe ground keeps this far from the walls"},
      {"forces.safe_ground_reach_fraction", &f.safe_ground_reach_fraction, above_up_to(0, 1), "", shoal, "rules.escape_to_safe_ground: share of the farthest reachable distance when d_s is out of reach"},
      {"forces.safe_ground_settle_iterations", &f.safe_ground_settle_iterations, between(0, 100000), "", shoal, "rules.escape_to_safe_ground: extra integration steps of the arena map on the first Escape step"},
      {"forces.escape_repulsion_weight", &f.escape_repulsion_weight, between(0, 1), "", shoal, "rules.escape_keeps_distance: weight of an Escape robot's repulsion from close neighbours"},
      {"forces.escape_course_half_angle", &f.escape_course_half_angle, between(0, 180), "deg", shoal, "rules.escape_towards_leader: safe ground within this angle of the direction of the robots it last followed"},
      {"adaptive.stride", &a.stride, between(0, 1), "", open, "U, change of alpha_A per control step"},
      {"adaptive.initial_alpha_A", &a.initial_alpha_A, between(0, 1), "", paper, "alpha_A at the start, Algorithm 1 line 2"},
      {"adaptive.fixed_alpha_A", &a.fixed_alpha_A, between(0, 1), "", open, "alpha_A of the fixed-ratio ablation"},
      {"adaptive.average_over", &a.average_over, between(0, 10000), "robots", open, "Avr(i) averages the distances to the k nearest neighbours seen; 0: all"},
      {"max_speed", &p.max_speed, positive(), "m/s", paper, "V_max of eq. (26); must equal the scenario's max_speed"},
      {"sensing_range", &p.sensing_range, positive(), "m", paper, "R_s of the robot's own sensors, as the robot knows it; must equal the scenario's sensing_range"},
      {"align", &p.align, named(), "", open, "what an Align robot does before it is recruited: hold still or separate (keep R_d)"},
      {"threat_memory_merge", &p.threat_memory_merge, non_negative(), "m", open, "sensed threats nearer than this to a remembered one are the same"},
      // baselines (their cross-field rules are in baseline_params.cpp)
      {"novak.cohesion_gain", &n.cohesion_gain, non_negative(), "1/s^2", baseline, "k_c, ours"},
      {"novak.separation_gain", &n.separation_gain, non_negative(), "m^2/s^2", baseline, "k_s, ours: k_c * R_d^2 for R_d = 3 m"},
      {"novak.alignment_gain", &n.alignment_gain, non_negative(), "1/s", baseline, "k_a, ours: just above critical damping of a pair"},
      {"novak.repulsion_gain", &n.repulsion_gain, non_negative(), "m/s^2", baseline, "k_r, threat and obstacles alike, ours"},
      {"novak.repulsion_range", &n.repulsion_range, positive(), "m", baseline, "where the escape term fades to zero, ours: R_s of the paper under study"},
      {"novak.passive_aligns_with_escaping_only", &n.passive_aligns_with_escaping_only, named(), "", baseline, "Passive mode aligns with the escaping neighbours only, ours"},
      {"novak.track_timeout_s", &n.track_timeout_s, positive(), "s", baseline, "a neighbour unseen this long loses its velocity estimate, ours"},
      {"berlinger.escape_angle_deg", &g.escape_angle_deg, above_up_to(0, 180), "deg", baseline, "heading = threat bearing +/- this, paper: fountain.py"},
      {"berlinger.require_threat_behind", &g.require_threat_behind, named(), "", baseline, "escape only from a threat behind, as fountain.py, ours: off"},
      {"berlinger.escape_until_safe_distance", &g.escape_until_safe_distance, named(), "", baseline, "keep escaping from the remembered threat until d_s, ours"},
      {"berlinger.threat_lost_timeout_s", &g.threat_lost_timeout_s, positive(), "s", baseline, "threat unseen this long: aggregate and turn, paper"},
      {"berlinger.min_escape_time_s", &g.min_escape_time_s, non_negative(), "s", baseline, "escape at least this long before regrouping, paper"},
      {"berlinger.regroup_distance_rd", &g.regroup_distance_rd, positive(), "R_d", baseline, "centroid nearer than this ends the escape, scaled"},
      {"berlinger.rejoin_distance_rd", &g.rejoin_distance_rd, positive(), "R_d", baseline, "centroid nearer than this ends aggregate-and-turn, scaled"},
      {"berlinger.aggregation_weight", &g.aggregation_weight, between(0, 1), "", baseline, "weight of the centroid against the escape angle, paper: fountain.py"},
      {"berlinger.lj_a", &g.lj_a, positive(), "", baseline, "Lennard-Jones repulsive exponent, paper: exp_LJpot.py"},
      {"berlinger.lj_b", &g.lj_b, positive(), "", baseline, "Lennard-Jones attractive exponent, paper: exp_LJpot.py"},
      {"berlinger.lj_epsilon", &g.lj_epsilon, positive(), "", baseline, "Lennard-Jones well depth; sets the speed via caudal_gain_hz, paper"},
      {"berlinger.lj_gamma", &g.lj_gamma, positive(), "", baseline, "Lennard-Jones force gain, paper: exp_LJpot.py"},
      {"berlinger.lj_clip_ratio", &g.lj_clip_ratio, greater_than(1), "", baseline, "r_const / r_target, paper"},
      {"berlinger.caudal_base_hz", &g.caudal_base_hz, positive(), "Hz", baseline, "caudal frequency at zero LJ magnitude, paper"},
      {"berlinger.caudal_gain_hz", &g.caudal_gain_hz, non_negative(), "Hz", baseline, "frequency per unit of LJ magnitude, paper"},
      {"berlinger.caudal_max_hz", &g.caudal_max_hz, positive(), "Hz", baseline, "frequency cap, reached at V_max, paper"},
      {"berlinger.caudal_range_deg", &g.caudal_range_deg, above_up_to(0, 180), "deg", baseline, "LJ aggregation moves only if the turn is smaller, paper"},
      {"berlinger.recruit_by_mode", &g.recruit_by_mode, named(), "", baseline, "robots that see a neighbour in Escape or Follow mode aggregate, ours"},
      {"berlinger.escape_once_per_threat", &g.escape_once_per_threat, named(), "", baseline, "a threat once escaped from never triggers again, paper; per threat is ours"},
      {"berlinger.threat_merge_distance", &g.threat_merge_distance, non_negative(), "m", baseline, "sensed threats nearer than this are the same one, ours"},
      {"berlinger.track_timeout_s", &g.track_timeout_s, positive(), "s", baseline, "neighbour heading estimate timeout, ours"},
  };
  // shoal's rules: one line each in kRuleSwitches (shoal_rules.hpp)
  for (const auto& s : kRuleSwitches) {
    out.push_back({std::string("rules.") + s.name, &(p.rules.*s.member), named(), "", shoal, s.meaning});
  }
  return out;
}

std::string range_text(const ParamField& f) {
  if (std::holds_alternative<bool*>(f.target)) return "true, false";
  if (std::holds_alternative<AlignBehaviour*>(f.target)) return "hold, separate";
  const ParamRange& r = f.range;
  auto num = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{}", v); };
  return fmt::format("{}{}, {}{}", r.open_lo ? "(" : "[", num(r.lo), num(r.hi), r.open_hi ? ")" : "]");
}

std::string value_text(const ParamField& f) {
  return std::visit(
      [](auto* target) -> std::string {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, AlignBehaviour>) {
          return *target == AlignBehaviour::Hold ? "hold" : "separate";
        } else if constexpr (std::is_same_v<T, bool>) {
          return *target ? "true" : "false";
        } else {
          return fmt::format("{}", *target);
        }
      },
      f.target);
}

}  // namespace shoal::agent
