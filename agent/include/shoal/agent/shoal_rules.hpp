#pragma once
// shoal's own rules: choices the paper does not make, each one switch. The
// paper's method as written ("paper") runs with every rule off; shoal's method
// ("shoal") with the defaults below. docs/algorithm.md gives each rule the
// measurement that justifies it.

namespace shoal::agent {

struct ShoalRules {
  /// A Follow robot that loses sight of every robot it follows heads for
  /// where it last saw one, until it sees one again or gets there.
  bool remember_target = true;
  /// With remember_target: a Follow robot that no longer sees a robot with an
  /// index lower than its own is cut off from whom it followed: it heads for
  /// where it last saw one until it is within R_d of the place or sees a
  /// robot with an index lower than its own was; with only higher indices in
  /// sight it also keeps its index.
  bool search_when_cut_off = true;
  /// With remember_target: the pull toward a remembered place is C_A at full
  /// weight, not alpha_A * C_A (Algorithm 1 weighs attraction to neighbours
  /// against repulsion from them; a remembered place is no neighbour).
  bool full_memory_pull = true;
  /// With remember_target: a follower that reaches the remembered place and
  /// sees nobody goes on once, R_s further, the way the robot it followed was
  /// moving when last seen, before it counts itself lost.
  bool go_on_when_lost = true;
  /// The Escape robot's command neuron is never the neuron it came from while
  /// eq. (14) has another candidate.
  bool escape_no_return = true;
  /// Robots nearer than forces.robot_obstacle_distance are bodies (-E) on a
  /// Follow robot's repulsion map too, instead of eq. (13)'s +E sources.
  bool repulsion_bodies = true;
  /// The Escape -> Follow hand-off happens only while the Escape robot senses
  /// no threat itself (the paper: whenever it sees a neighbour turn Escape).
  bool handoff_needs_no_threat = true;
  /// A Follow robot turns Escape only for a threat that appears within its
  /// range (ThreatAppearance); the paper's "detects a new threat" read
  /// literally is any threat the robot does not remember yet.
  bool new_threat_in_range_only = true;
  /// A neuron with negative external input (an obstacle) is never a command
  /// neuron; the paper relies on its negative activity alone.
  bool skip_obstacle_cells = true;
  /// eq. (14) with no non-negative candidate (every free neighbour inhibited)
  /// takes the least inhibited free neighbour instead of no force.
  bool inhibited_fallback = true;
  /// The obstacle term sum [x_l]- of eq. (25) is read from a map of the
  /// obstacles and walls alone: robot bodies (robot_obstacle_distance) on
  /// the attraction map would otherwise count as obstacles and drive alpha_A
  /// up in a crowd, against the rule's intent.
  bool inhibition_without_bodies = false;
  /// The Escape robot climbs towards safe ground (SafeGround: cells beyond
  /// the escape distance from every threat it remembers and away from the
  /// arena walls, as +E on its arena map) instead of descending the threats'
  /// activity alone, whose lowest values lie at walls and in corners.
  bool escape_to_safe_ground = true;
  /// The Escape robot's escape distance grows with the swarm it has seen
  /// (forces.safe_distance + escape_distance_per_robot per robot, itself
  /// included, beyond forces.escape_distance_swarm, the 13 robots d_s was
  /// chosen for): a larger swarm needs its head further away. (Per robot
  /// beyond the first, 13-robot swarms lost runs: moving 39 -> 34 of 40.)
  bool escape_distance_grows = true;

  /// rules.escape_to_safe_ground: a robot remembers where it was when it
  /// joined the escape (turned Follow), and as an Escape robot keeps its
  /// escape distance from that place too. A follower that turns Escape on a
  /// new threat never sensed the first one; the place its flight began is
  /// what its own senses tell it of where that danger was.
  bool flee_flight_origin = true;
  /// An Escape robot keeps its distance from other Escape robots within R_d
  /// as a Follow robot does from its neighbours (eq. 15, weighted
  /// escape_repulsion_weight), instead of F_RT alone: several Escape robots
  /// fleeing to the same ground would otherwise run into each other.
  /// (From every neighbour, its followers held a leader of 40 robots in place.)
  bool escape_keeps_distance = true;
  /// The hand-off of Sec. III-A when the old Escape robot did not see the
  /// switch: an Escape robot that sees an Escape robot which turned Escape
  /// after it did (as far as its own sightings tell: the first view that
  /// showed it in Escape mode) turns Follow; two that turned at the same step
  /// leave the lead to the lower marker id. Without it two Escape robots
  /// that never saw each other switch both lead, and the swarm splits.
  bool newest_escape_leads = true;
  /// rules.escape_to_safe_ground: an Escape robot keeps its escape distance
  /// also from every place where it saw a neighbour turn Follow -> Escape
  /// (ModeObserver::alarm_places): a threat it never sensed itself lies
  /// within R_s of there. Without it the newest Escape robot, which knows
  /// only the threat it sensed, led its swarm back beside the older ones.
  bool flee_alarm_places = true;
  /// rules.escape_to_safe_ground: a follower that turns Escape heads for the
  /// safe ground that lies within forces.escape_course_half_angle of the
  /// direction in which it last saw the robots it followed (up its swarm's
  /// hierarchy, towards the older Escape robot), where there is any: on its
  /// way it meets the older Escape robot, which then hands over.
  bool escape_towards_leader = true;

  /// Every rule off: the paper's method as written.
  static ShoalRules none();
};


/// Each rule's name in params.yaml (group `rules`), its switch and what it
/// does in one line: the parameter registry (param_registry.cpp) takes the
/// rules from here, so a new rule is one line below.
struct RuleSwitch {
  const char* name;
  bool ShoalRules::*member;
  const char* meaning;
};
inline constexpr RuleSwitch kRuleSwitches[] = {
    {"remember_target", &ShoalRules::remember_target,
     "a follower that loses sight of all it follows heads for where it last saw one"},
    {"search_when_cut_off", &ShoalRules::search_when_cut_off,
     "a follower that no longer sees a lower index searches where it last saw one"},
    {"full_memory_pull", &ShoalRules::full_memory_pull,
     "the pull toward a remembered place is C_A, not alpha_A * C_A"},
    {"go_on_when_lost", &ShoalRules::go_on_when_lost,
     "a follower that finds nobody at the remembered place goes on R_s, once"},
    {"escape_no_return", &ShoalRules::escape_no_return,
     "the Escape robot never steers back to the neuron it came from while another is a candidate"},
    {"repulsion_bodies", &ShoalRules::repulsion_bodies,
     "robots within robot_obstacle_distance are -E on a follower's repulsion map too"},
    {"handoff_needs_no_threat", &ShoalRules::handoff_needs_no_threat,
     "the Escape robot hands over only while it senses no threat itself"},
    {"new_threat_in_range_only", &ShoalRules::new_threat_in_range_only,
     "a threat is new to a follower only when it appears within range"},
    {"skip_obstacle_cells", &ShoalRules::skip_obstacle_cells,
     "an obstacle neuron is never a command neuron"},
    {"inhibited_fallback", &ShoalRules::inhibited_fallback,
     "eq. (14) with no candidate takes the least inhibited neighbour"},
    {"inhibition_without_bodies", &ShoalRules::inhibition_without_bodies,
     "sum [x_l]- of eq. (25) from obstacles and walls alone, not robot bodies"},
    {"escape_to_safe_ground", &ShoalRules::escape_to_safe_ground,
     "the Escape robot climbs towards safe ground (+E) instead of descending the threats' activity"},
    {"escape_distance_grows", &ShoalRules::escape_distance_grows,
     "d_s grows with the swarm the Escape robot has seen, beyond forces.escape_distance_swarm robots"},
    {"flee_flight_origin", &ShoalRules::flee_flight_origin,
     "an Escape robot keeps its escape distance from where it joined the escape"},
    {"escape_keeps_distance", &ShoalRules::escape_keeps_distance,
     "an Escape robot keeps R_d from other Escape robots"},
    {"newest_escape_leads", &ShoalRules::newest_escape_leads,
     "an Escape robot hands over to one it sees turned Escape after it did (at the same step: the lower id leads)"},
    {"flee_alarm_places", &ShoalRules::flee_alarm_places,
     "an Escape robot keeps its escape distance from where it saw neighbours turn Escape"},
    {"escape_towards_leader", &ShoalRules::escape_towards_leader,
     "a follower turning Escape heads for the safe ground towards the robots it followed"},
};

inline ShoalRules ShoalRules::none() {
  ShoalRules r;
  for (const auto& s : kRuleSwitches) r.*s.member = false;
  return r;
}

}  // namespace shoal::agent
