# Topic shoal/agent_<id>/debug (agent <id> -> observer only): the landscape the
# robot steers by and its alpha_A. activity is row-major by y: activity[iy*width + ix].
uint32 robot_id
int64 step
int32 width
int32 height
float64 origin_x
float64 origin_y
float64 cell_size
float64[] activity
float64 alpha_attraction
