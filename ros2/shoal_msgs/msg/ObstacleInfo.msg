# An obstacle as the scenario places it: initial centre and radius [m],
# constant velocity [m/s], reflected at the walls when bounce is set.
float64 x
float64 y
float64 radius
float64 vx
float64 vy
bool bounce
