# An obstacle within sensing range [m].
float64 x
float64 y
float64 radius
