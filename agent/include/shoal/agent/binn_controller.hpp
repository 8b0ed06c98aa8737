#pragma once
// The paper's controller (Sec. III): modes and hierarchy, BINN virtual
// forces and the self-adaptive ratio. The ratio rule selects the method:
// Neurodynamic = "proposed", Fixed = "fixed-ratio", DistanceOnly = "zhao".
//
// Maps: the Escape robot steers by one map covering the arena (threats it
// remembers +E, obstacles it senses -E); a Follow robot by two maps of
// local_size^2 cells centred on itself, one with attraction inputs (I_att,
// eq. 10) and one with repulsion inputs (I_rep, eq. 13). Every map evolves
// in time: each control step integrates eq. (6) `iterations` times.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "shoal/agent/adaptive_ratio.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/agent/neighbour_motion.hpp"
#include "shoal/agent/neural_map.hpp"
#include "shoal/agent/threat_memory.hpp"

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
  const ThreatMemory& threat_memory() const { return memory_; }

 private:
  /// eq. (16): F_RT of the Escape robot.
  Eigen::Vector2d escape_force(const SensorView& view);
  /// eq. (24): F_RS of a Follow robot (also updates alpha by Algorithm 1).
  Eigen::Vector2d follow_force(const SensorView& view);
  /// search_when_cut_off: a Follow robot that no longer sees a robot with an
  /// index lower than its own searches where it last saw one; with only
  /// higher indices in sight it also keeps its index.
  void update_search(const SensorView& view, std::int32_t index_before);
  /// Repulsion from neighbours nearer than R_d (Align robots with AlignBehaviour::Separate).
  Eigen::Vector2d separation_force(const SensorView& view);
  void prepare_local_maps(const SensorView& view);
  void stamp_obstacles(NeuralMap& map, const SensorView& view) const;
  /// Robots within forces.robot_obstacle_distance are bodies in the way: -E,
  /// like obstacles (eq. 10, 13), except those in `except` (the robot's targets).
  void stamp_robot_obstacles(NeuralMap& map, const SensorView& view, const std::vector<SensedRobot>* except) const;

  AgentParams params_;
  ShuntingParams shunting_;
  RatioRule rule_;
  Mode mode_ = Mode::Align;
  std::int32_t hierarchy_ = kNoHierarchy;
  double alpha_A_;
  double heading_ = 0.0;
  bool have_heading_ = false;
  ThreatMemory memory_;
  ThreatAppearance appearance_;
  std::map<std::uint32_t, Mode> last_seen_modes_;  ///< what each tracked neighbour showed last step
  std::optional<Eigen::Vector2d> last_target_;     ///< where the robot last saw one it follows [m]
  Eigen::Vector2d last_target_velocity_ = Eigen::Vector2d::Zero();  ///< that robot's velocity then [m/s]
  bool went_on_ = false;                           ///< go_on_when_lost: moved the memory on once already
  NeighbourMotion motion_{1.0};                    ///< neighbours' velocities from successive sightings
  bool searching_ = false;                         ///< cut off: heads for last_target_ (search_when_cut_off)
  std::int32_t search_index_ = kNoHierarchy;       ///< its index when the search began
  std::optional<NeuralMap> arena_map_;             ///< Escape robot's map (lazily created)
  std::optional<Cell> escape_cell_;                ///< the arena-map neuron it is on
  std::optional<Cell> escape_came_from_;           ///< the one it was on before (escape_no_return)
  std::optional<NeuralMap> attraction_map_;        ///< Follow robot's local maps
  std::optional<NeuralMap> repulsion_map_;
  enum class Steering { None, Arena, Local } steering_ = Steering::None;
};

}  // namespace shoal::agent
