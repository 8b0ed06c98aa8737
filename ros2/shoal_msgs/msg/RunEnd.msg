# Topic rt/shoal/world/end (world -> observer, once after the last step).
int64 steps
float64 time_s
string reason
# Real-time mode: commands applied although they answered an older view.
int64 stale_commands
# Robots the world declared lost at any time during the run.
uint32[] lost_robots
# RunInfo was published: a late reader that got RunEnd first waits for it.
bool started
