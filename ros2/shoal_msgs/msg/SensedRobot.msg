# A neighbour within sensing range: where it is and what its body shows.
uint32 MODE_ALIGN=0
uint32 MODE_ESCAPE=1
uint32 MODE_FOLLOW=2

uint32 id
float64 x
float64 y
uint32 mode
int32 hierarchy
