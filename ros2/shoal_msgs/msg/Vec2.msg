# A point or vector in the arena [m].
float64 x
float64 y
