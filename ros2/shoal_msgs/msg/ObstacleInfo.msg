# An obstacle as the scenario places it: its reference point, radius (circle;
# half the thickness of a wall), constant velocity [m/s] reflected at the walls
# when bounce is set, its shape (points relative to the reference point) and an
# optional path of waypoints followed at path_speed, looping if path_loop.
uint32 SHAPE_CIRCLE=0
uint32 SHAPE_POLYGON=1
uint32 SHAPE_WALL=2

float64 x
float64 y
float64 radius
float64 vx
float64 vy
bool bounce
uint32 shape
Vec2[] points
Vec2[] waypoints
float64 path_speed
bool path_loop
