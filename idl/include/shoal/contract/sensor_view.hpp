#pragma once
// What one robot senses in one step (eq. 4): the world fills it with only what
// lies within R_s of that robot. Units: metres, seconds, radians.

#include <cstdint>
#include <vector>

#include "shoal/contract/mode.hpp"

namespace shoal {

struct Pose {
  double x = 0.0;        ///< [m]
  double y = 0.0;        ///< [m]
  double heading = 0.0;  ///< [rad], direction of the last motion command
};

/// A neighbour as seen by the robot's sensors: position and the mode and
/// hierarchical index shown on its body. The id is what a marker (tag) reads.
struct SensedRobot {
  std::uint32_t id = 0;
  double x = 0.0;
  double y = 0.0;
  Mode mode = Mode::Align;
  std::int32_t hierarchy = kNoHierarchy;
};

/// One segment of an obstacle's boundary clipped to the sensing disk
/// (docs/world.md, "Sensing"): a straight edge, or a chord of a curved one
/// (its ends on the true curve, within 1 cm of it). Segments of one connected
/// piece of boundary carry the same `piece` number and follow each other.
struct SensedObstacle {
  double x0 = 0.0;  ///< [m]
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
  std::uint32_t piece = 0;  ///< numbered from 0 within the view
};

struct SensedThreat {
  double x = 0.0;
  double y = 0.0;
};

/// The workspace W: the axis-aligned rectangle [0,width] x [0,height].
/// It is the robot's operating area (a geofence), known to every robot.
struct Arena {
  double width = 0.0;
  double height = 0.0;
};

struct SensorView {
  std::uint32_t robot_id = 0;
  std::int64_t step = 0;  ///< lock-step index k; the command must echo it
  double time_s = 0.0;    ///< world time of this view [s]
  double dt_s = 0.0;      ///< control period Delta t [s]
  Arena arena;
  Pose self;
  std::vector<SensedRobot> robots;
  std::vector<SensedObstacle> obstacles;
  std::vector<SensedThreat> threats;
};

}  // namespace shoal
