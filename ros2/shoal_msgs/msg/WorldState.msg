# Topic rt/shoal/world/state (world -> observer): the ground truth of one step.
int64 step
float64 time_s
RobotState[] robots
ObstaclePosition[] moving_obstacles
WorldEvent[] events
bool escaped
