# shoal agent parameters: the defaults built into shoal-agent and shoal-sim.
# Every key is optional; see README "Parameters" for units, ranges and why
# each value the paper leaves open was chosen.
binn:
  A: 15            # passive decay rate (paper)
  B: 1             # upper bound of activity (paper)
  D: 1             # lower bound magnitude (paper)
  mu: 1            # lateral weight, w = mu/|kl| (paper)
  beta: 1          # inhibitory lateral weight, g = beta*w (open)
  sigma: -0.5      # inhibitory threshold (paper)
  E: 70            # external input magnitude (paper)
  cell_size: 1     # L_n [m] (paper)
  r0: 1.4142135623730951  # receptive radius [m] (paper)
  dt: 0.01         # neural integration step [s] (open)
  iterations: 10   # integration steps per control step (open)
  local_size: 17   # side of a Follow robot's local maps [cells] (open)
forces:
  C_A: 4           # attractive gain (open)
  C_R: 2           # repulsive gain; also the Escape robot's speed (open)
  desired_distance: 3      # R_d [m] (paper)
  safe_distance: 35        # d_s of eq. (16) [m] (open)
  robot_obstacle_distance: 1.5  # robots this near are bodies (-E) on own maps [m] (open)
adaptive:
  stride: 0.1      # U per control step (open)
  initial_alpha_A: 0.5     # (paper)
  fixed_alpha_A: 0.5       # fixed-ratio ablation (open)
  average_over: 1  # Avr(i) over the k nearest neighbours (open)
max_speed: 1.4     # V_max [m/s] (paper)
sensing_range: 8   # R_s [m] (paper)
align: hold        # what an Align robot does (open)
remember_target: true    # a follower that loses sight of all it follows heads for where it last saw one (open)
search_when_cut_off: true  # a follower cut off from those it followed searches where it last saw one and keeps its index (open)
full_memory_pull: true     # the pull toward a remembered place is C_A, not alpha_A * C_A (open)
threat_memory_merge: 1   # [m] (open)
