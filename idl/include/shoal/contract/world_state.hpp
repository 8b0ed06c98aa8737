#pragma once
// Ground truth the world publishes for the observer only (never to agents):
// the scenario as run (RunInfo, once) and the state of every step.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shoal/contract/mode.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal {

/// The outline kinds of an obstacle (docs/world.md). A box, rotated or not,
/// is a Polygon with four vertices.
enum class ShapeKind : std::uint8_t {
  Circle = 0,   ///< centre (x, y), radius
  Polygon = 1,  ///< simple polygon, convex or concave: `points`, counter-clockwise
  Wall = 2,     ///< the points within `radius` of the segment points[0]-points[1] (rounded ends)
};

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// One obstacle, a rigid body that translates and never turns. (x, y) is its
/// reference point, the centre of its bounding box as written; every moving
/// obstacle's position in WorldState is that point.
struct ObstacleInfo {
  double x = 0.0;       ///< initial reference point [m]
  double y = 0.0;
  double radius = 0.0;  ///< Circle: radius; Wall: half the thickness; Polygon: 0 [m]
  double vx = 0.0;      ///< constant velocity [m/s] (0 for static or for a path)
  double vy = 0.0;
  bool bounce = false;  ///< the whole body's velocity flips at the arena walls
  ShapeKind shape = ShapeKind::Circle;
  std::vector<Vec2> points{};   ///< Polygon vertices / Wall ends, relative to (x, y) [m]
  std::vector<Vec2> waypoints{};  ///< path of the reference point, followed after (x, y) [m]
  double path_speed = 0.0;      ///< speed along the path [m/s]
  bool loop = false;            ///< after the last waypoint, back to (x, y) and round again
};

constexpr std::string_view to_string(ShapeKind k) {
  switch (k) {
    case ShapeKind::Circle: return "circle";
    case ShapeKind::Polygon: return "polygon";
    case ShapeKind::Wall: return "wall";
  }
  return "?";
}

/// True if the obstacle ever moves.
inline bool moves(const ObstacleInfo& o) { return o.vx != 0.0 || o.vy != 0.0 || !o.waypoints.empty(); }

struct ThreatInfo {
  double x = 0.0;
  double y = 0.0;
  double appear_at_s = 0.0;
};

/// Everything the observer needs of the scenario; published once, before step 0.
struct RunInfo {
  std::string scenario_name;
  std::string scenario_text;  ///< the scenario file as loaded, copied into the run directory
  std::uint64_t seed = 0;
  Arena arena;
  double dt_s = 0.0;
  double t_max_s = 0.0;
  double danger_radius = 0.0;  ///< the scenario's safe_distance, the metric's success radius [m] (not the agent's d_s)
  double sensing_range = 0.0;  ///< R_s [m]
  double robot_radius = 0.0;   ///< [m]
  double max_speed = 0.0;      ///< V_max enforced by the world [m/s]
  std::vector<std::uint32_t> robot_ids;
  std::vector<ObstacleInfo> obstacles;
  std::vector<ThreatInfo> threats;
  std::string method;          ///< controller method the agents reported ("" if unknown)
  std::string params_sha256;   ///< digest of the agents' effective parameters
};

enum class RobotStatus : std::uint8_t { Active = 0, Lost = 1 };

struct RobotState {
  std::uint32_t id = 0;
  double x = 0.0;        ///< pose at the start of the step [m]
  double y = 0.0;
  double heading = 0.0;  ///< command applied this step [rad]
  double speed = 0.0;    ///< [m/s] after the world's clamp
  Mode mode = Mode::Align;
  std::int32_t hierarchy = kNoHierarchy;
  double alpha_attraction = 0.5;
  RobotStatus status = RobotStatus::Active;
};

struct ObstaclePosition {
  std::uint32_t index = 0;  ///< into RunInfo::obstacles
  double x = 0.0;
  double y = 0.0;
};

enum class EventKind : std::uint8_t {
  ThreatAppeared = 0,     ///< other = threat index
  RobotCollision = 1,     ///< robot_id, other = other robot id (contact onset)
  ObstacleCollision = 2,  ///< other = obstacle index (contact onset)
  WallContact = 3,        ///< robot reached the arena boundary (onset)
  AgentLost = 4,          ///< the world stopped hearing from the agent
  AgentRejoined = 5,
  CommandRejected = 6,    ///< non-finite values, wrong step or foreign writer
  CommandClamped = 7,     ///< speed above V_max or negative
  ModeChanged = 8,        ///< derived by the observer; other = new mode
};

struct WorldEvent {
  EventKind kind = EventKind::ThreatAppeared;
  std::uint32_t robot_id = 0;
  std::int64_t other = 0;
  std::string detail;
};

struct WorldState {
  std::int64_t step = 0;
  double time_s = 0.0;
  std::vector<RobotState> robots;           ///< sorted by id
  std::vector<ObstaclePosition> moving_obstacles;
  std::vector<WorldEvent> events;           ///< what happened during this step
  /// The world's judgment: every robot not lost is at least the danger
  /// radius from every threat that has appeared (docs/runs.md, "Metrics").
  bool escaped = false;
};

constexpr std::string_view to_string(EventKind k) {
  switch (k) {
    case EventKind::ThreatAppeared: return "threat_appeared";
    case EventKind::RobotCollision: return "robot_collision";
    case EventKind::ObstacleCollision: return "obstacle_collision";
    case EventKind::WallContact: return "wall_contact";
    case EventKind::AgentLost: return "agent_lost";
    case EventKind::AgentRejoined: return "agent_rejoined";
    case EventKind::CommandRejected: return "command_rejected";
    case EventKind::CommandClamped: return "command_clamped";
    case EventKind::ModeChanged: return "mode_changed";
  }
  return "?";
}

/// End marker: the world publishes it once after the last step.
struct RunEnd {
  std::int64_t steps = 0;    ///< number of steps simulated
  double time_s = 0.0;       ///< world time at the end [s]
  std::string reason;        ///< "escaped", "t_max", "interrupted", "start_timeout", ...
};

}  // namespace shoal
