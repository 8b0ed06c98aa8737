# Where a moving obstacle (index into RunInfo.obstacles) is in this step [m].
uint32 index
float64 x
float64 y
