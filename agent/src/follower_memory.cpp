#include "shoal/agent/follower_memory.hpp"

#include <algorithm>
#include <cmath>

#include "shoal/agent/hierarchy.hpp"

namespace shoal::agent {
namespace {

// Slower than this a sighted robot is standing (sensing noise, jitter) [m/s].
constexpr double kMovingSpeed = 0.1;

double distance(const SensedRobot& r, const Pose& p) { return std::hypot(r.x - p.x, r.y - p.y); }

}  // namespace

FollowerMemory::FollowerMemory(const ShoalRules& rules, double desired_distance, double cell_size,
                               double sensing_range)
    : rules_(rules), desired_distance_(desired_distance), cell_size_(cell_size), sensing_range_(sensing_range) {}

void FollowerMemory::forget() {
  searching_ = false;
  last_target_.reset();
}

std::int32_t FollowerMemory::update_search(const SensorView& view, std::int32_t index_before, std::int32_t index) {
  if (!(rules_.remember_target && rules_.search_when_cut_off)) {
    searching_ = false;
    return index;
  }
  const bool memory_ahead =
      last_target_ && (*last_target_ - Eigen::Vector2d(view.self.x, view.self.y)).norm() > desired_distance_;
  if (!memory_ahead || index_before < 1) {
    searching_ = false;
    return index;
  }
  if (searching_ && lower_index_count(view.robots, search_index_) > 0) {
    searching_ = false;  // sees a robot as near the Escape robot as the one it lost
  } else if (index > index_before) {
    // No robot with an index lower than its own is in sight any more: it lost
    // whom it followed. Peers of its index may still be in sight, but they are
    // no nearer the Escape robot than it is; its own memory is a direction.
    if (!searching_) search_index_ = index_before;
    searching_ = true;
    // Only robots with a higher index in sight (a rise by two or more): they
    // got their index from it or from each other, so they are no reason to
    // count up. It keeps its index, so its own followers keep following it.
    if (index > index_before + 1) return index_before;
  }
  return index;
}

std::optional<Eigen::Vector2d> FollowerMemory::place_to_head_for(const SensorView& view,
                                                                 std::vector<SensedRobot>& targets,
                                                                 const NeighbourMotion& motion) {
  const Eigen::Vector2d self_p(view.self.x, view.self.y);
  if (searching_) {
    if (!last_target_ || (*last_target_ - self_p).norm() <= desired_distance_) {
      searching_ = false;  // got where it last saw whom it followed: follows whom it sees
      last_target_.reset();
    } else {
      targets.clear();  // the robots it sees now are no nearer the Escape robot
      return last_target_;
    }
  }
  if (!targets.empty()) {
    const auto closest = std::min_element(targets.begin(), targets.end(), [&](const auto& a, const auto& b) {
      return distance(a, view.self) < distance(b, view.self);
    });
    last_target_ = Eigen::Vector2d(closest->x, closest->y);
    last_target_velocity_ = motion.velocity(closest->id).value_or(Eigen::Vector2d::Zero());
    went_on_ = false;
    return std::nullopt;
  }
  if (!rules_.remember_target || !last_target_) return std::nullopt;
  if ((*last_target_ - self_p).norm() <= cell_size_ && rules_.go_on_when_lost && !went_on_ &&
      last_target_velocity_.norm() > kMovingSpeed) {
    // nobody where it last saw whom it followed: that robot moved on, so
    // does it, once, one sensing range the way that robot was going
    *last_target_ += sensing_range_ * last_target_velocity_.normalized();
    went_on_ = true;
  }
  if ((*last_target_ - self_p).norm() <= cell_size_) {
    last_target_.reset();  // got there and nobody is in sight: lost
    return std::nullopt;
  }
  return last_target_;
}

}  // namespace shoal::agent
