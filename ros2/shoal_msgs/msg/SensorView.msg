# Topic shoal/agent_<id>/sensor (world -> agent <id>): what one robot senses in
# one step, or the end-of-run marker (kind VIEW_END, reason in end_reason).
uint32 VIEW_STEP=0
uint32 VIEW_END=1

uint32 kind
uint32 robot_id
int64 step
float64 time_s
float64 dt_s
# R_s and V_max as the world enforces them (the scenario's): an agent whose
# own parameters say otherwise refuses to run.
float64 sensing_range
float64 max_speed
Arena arena
Pose self
SensedRobot[] robots
SensedObstacle[] obstacles
SensedThreat[] threats
string end_reason
