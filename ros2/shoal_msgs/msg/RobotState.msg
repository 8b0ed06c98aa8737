# One robot's ground truth in one step.
uint32 MODE_ALIGN=0
uint32 MODE_ESCAPE=1
uint32 MODE_FOLLOW=2
uint32 ROBOT_ACTIVE=0
uint32 ROBOT_LOST=1

uint32 id
float64 x
float64 y
float64 heading
float64 speed
uint32 mode
int32 hierarchy
float64 alpha_attraction
uint32 status
