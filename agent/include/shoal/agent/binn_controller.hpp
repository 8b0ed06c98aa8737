#pragma once
// The BINN controller of Sec. III: modes and hierarchy, BINN virtual forces
// and the self-adaptive ratio. The ratio rule selects the method: Neurodynamic
// = "paper" (every shoal rule off) or "shoal", Fixed = "fixed-ratio",
// DistanceOnly = "zhao".
//
// One step: gather the mode inputs -> mode and index -> stamp the inputs of
// the robot's maps -> integrate them -> adapt the ratio -> sum the forces.
// Maps: the Escape robot steers by one map covering the arena (threats it
// remembers, obstacles it senses); a Follow robot by two maps of
// local_size^2 cells centred on itself, one with attraction inputs (I_att,
// eq. 10) and one with repulsion inputs (I_rep, eq. 13). Every map evolves
// in time: each control step integrates eq. (6) `iterations` times.

#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "shoal/agent/adaptive_ratio.hpp"
#include "shoal/agent/command_neuron.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/agent/escape_trail.hpp"
#include "shoal/agent/follower_memory.hpp"
#include "shoal/agent/mode_observer.hpp"
#include "shoal/agent/neighbour_motion.hpp"
#include "shoal/agent/neural_map.hpp"
#include "shoal/agent/safe_ground.hpp"

namespace shoal::agent {

/// Avr(i) of eq. (25): mean of the k smallest distances (all when k <= 0).
double average_neighbour_distance(std::vector<double> distances, int k);

class BinnController final : public Controller {
 public:
  BinnController(const AgentParams& params, RatioRule rule);

  Command step(const SensorView& view) override;
  DebugSnapshot debug() const override;

  Mode mode() const { return mode_; }
  std::int32_t hierarchy() const { return hierarchy_; }
  double alpha_attraction() const { return alpha_A_; }
  const ThreatMemory& threat_memory() const { return modes_.memory(); }
  /// The distance from its threats the Escape robot escapes to: d_s, grown
  /// with the robots it has seen under rules.escape_distance_grows [m].
  double escape_distance() const;
  const SafeGround& safe_ground() const { return safe_; }

 private:
  /// eq. (16): F_RT of the Escape robot.
  Eigen::Vector2d escape_force(const SensorView& view);
  /// rules.escape_to_safe_ground: F_RT towards safe ground.
  Eigen::Vector2d safe_ground_force(const SensorView& view, NeuralMap& map);
  /// eq. (24): F_RS of a Follow robot (also updates alpha by Algorithm 1).
  Eigen::Vector2d follow_force(const SensorView& view);
  /// Repulsion from neighbours nearer than R_d (Align robots with AlignBehaviour::Separate).
  Eigen::Vector2d separation_force(const SensorView& view);
  void prepare_local_maps(const SensorView& view);
  /// sum over Escape robots within R_d of eq. (15)'s f_R on the repulsion map
  /// (its inputs stamped here); `close` gets their number.
  Eigen::Vector2d neighbour_repulsion(const SensorView& view, int& close);
  /// Robots nearer than this are -E bodies on a repulsion map (rules.repulsion_bodies; else -1: none).
  double body_reach() const;
  /// Whether cell c lies within the escape course's cone (rules.escape_towards_leader).
  bool on_course(const NeuralMap& map, Cell c) const;
  /// sum [x_l]- of eq. (25) around the robot's cell (rules.inhibition_without_bodies:
  /// on a map of the obstacles and walls alone).
  double obstacle_inhibition(const SensorView& view, const NeuralMap& attraction, Cell here);

  AgentParams params_;
  ShuntingParams shunting_;
  RatioRule rule_;
  CommandRules command_rules_;
  Mode mode_ = Mode::Align;
  std::int32_t hierarchy_ = kNoHierarchy;
  double alpha_A_;
  double heading_ = 0.0;
  bool have_heading_ = false;
  ModeObserver modes_;
  FollowerMemory follower_;
  EscapeTrail trail_;
  SafeGround safe_;
  NeighbourMotion motion_{1.0};                ///< neighbours' velocities from successive sightings
  std::unordered_set<std::uint32_t> seen_ids_; ///< every robot it has seen (rules.escape_distance_grows)
  std::optional<SensedThreat> flight_origin_;  ///< where it joined the escape (rules.flee_flight_origin)
  std::int64_t escape_step_ = 0;               ///< the step it last turned Escape (rules.newest_escape_leads)
  double last_speed_ = 0.0;                    ///< the speed it last commanded [m/s]
  static constexpr double kMovingSpeed = 0.2;  ///< faster than this a robot is moving, not at rest [m/s]
  std::optional<Eigen::Vector2d> towards_followed_;  ///< unit direction to the robots it last followed
  struct Course { Eigen::Vector2d from, direction; };
  std::optional<Course> escape_course_;        ///< rules.escape_towards_leader: set when it turns Escape from Follow
  std::vector<Cell> course_cells_;             ///< the safe cells on that course, this step (kept to reuse its storage)
  std::optional<NeuralMap> arena_map_;         ///< Escape robot's map (lazily created)
  bool arena_settled_ = false;                 ///< safe ground: the arena map had its first long integration
  std::optional<NeuralMap> attraction_map_;    ///< Follow robot's local maps
  std::optional<NeuralMap> repulsion_map_;
  std::optional<NeuralMap> inhibition_map_;    ///< obstacles and walls alone (rules.inhibition_without_bodies)
  enum class Steering { None, Arena, Local } steering_ = Steering::None;
};

}  // namespace shoal::agent
