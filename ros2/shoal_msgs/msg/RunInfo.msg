# Topic rt/shoal/world/run (world -> observer, once before step 0): the scenario as run.
string scenario_name
string scenario_text
uint64 seed
Arena arena
float64 dt_s
float64 t_max_s
float64 safe_distance
float64 sensing_range
float64 robot_radius
float64 max_speed
uint32[] robot_ids
ObstacleInfo[] obstacles
ThreatInfo[] threats
string method
string params_sha256
