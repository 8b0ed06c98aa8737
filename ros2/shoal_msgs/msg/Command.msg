# Topic shoal/agent_<id>/cmd (agent <id> -> world): a motion command answering
# one SensorView, or the agent's hello (kind COMMAND_HELLO) for the start barrier.
uint32 COMMAND_STEP=0
uint32 COMMAND_HELLO=1
uint32 MODE_ALIGN=0
uint32 MODE_ESCAPE=1
uint32 MODE_FOLLOW=2

uint32 kind
uint32 robot_id
int64 step
float64 heading
float64 speed
uint32 mode
int32 hierarchy
float64 alpha_attraction
string method
string params_sha256
# Hello only (0 in a step command): R_s and V_max in the agent's parameters,
# so the world can warn when they are not the scenario's.
float64 sensing_range
float64 max_speed
