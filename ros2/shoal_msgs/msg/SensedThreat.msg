# A threat within sensing range [m].
float64 x
float64 y
