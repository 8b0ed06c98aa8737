# A robot's position [m] and heading [rad] in the arena frame.
float64 x
float64 y
float64 heading
