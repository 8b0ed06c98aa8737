# The workspace [0,width] x [0,height] [m].
float64 width
float64 height
