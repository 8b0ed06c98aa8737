#pragma once
// A Follow robot's memory of whom it followed (rules.remember_target and the
// rules built on it): where it last saw one of its targets and how that robot
// was moving, and whether it is searching for them (rules.search_when_cut_off).
// Everything here comes from the robot's own sightings.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "shoal/agent/neighbour_motion.hpp"
#include "shoal/agent/shoal_rules.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent {

class FollowerMemory {
 public:
  /// @param desired_distance R_d [m]: a search ends this near the place
  /// @param cell_size L_n [m]: a remembered place this near is reached
  /// @param sensing_range R_s [m]: how far go_on_when_lost moves the place
  FollowerMemory(const ShoalRules& rules, double desired_distance, double cell_size, double sensing_range);

  /// The robot left Follow mode: a memory from before is no place to search later.
  void forget();

  /// search_when_cut_off, after the hierarchy index was recomputed from
  /// `index_before` to `index`: a robot that no longer sees an index lower than
  /// its own searches; with only higher indices in sight it keeps its index.
  /// @return the index the robot takes
  std::int32_t update_search(const SensorView& view, std::int32_t index_before, std::int32_t index);

  /// Given this step's attraction targets, @return the remembered place to
  /// head for instead (a searching robot clears `targets`), or none; when it
  /// follows targets it remembers the closest.
  std::optional<Eigen::Vector2d> place_to_head_for(const SensorView& view, std::vector<SensedRobot>& targets,
                                                   const NeighbourMotion& motion);

 private:
  ShoalRules rules_;
  double desired_distance_;
  double cell_size_;
  double sensing_range_;
  std::optional<Eigen::Vector2d> last_target_;  ///< where the robot last saw one it follows [m]
  Eigen::Vector2d last_target_velocity_ = Eigen::Vector2d::Zero();  ///< that robot's velocity then [m/s]
  bool went_on_ = false;                        ///< go_on_when_lost: moved the memory on once already
  bool searching_ = false;                      ///< cut off: heads for last_target_
  std::int32_t search_index_ = 0;               ///< its index when the search began
};

}  // namespace shoal::agent
