# One piece of an obstacle's boundary within sensing range: a segment from
# (x0, y0) to (x1, y1) [m]; segments of one connected piece share `piece`.
float64 x0
float64 y0
float64 x1
float64 y1
uint32 piece
