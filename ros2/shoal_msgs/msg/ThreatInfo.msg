# A threat and the time it appears [s].
float64 x
float64 y
float64 appear_at_s
