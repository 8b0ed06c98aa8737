# shoal agent parameters: the defaults built into shoal-agent and shoal-sim.
# Every key is optional; see docs/algorithm.md "Parameters" for units, ranges and why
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
  escape_distance_per_robot: 0.5    # rules.escape_distance_grows: d_s grows per robot seen [m] (shoal)
  safe_ground_wall_margin: 8        # rules.escape_to_safe_ground: safe ground this far from walls [m] (shoal)
  safe_ground_reach_fraction: 0.9   # rules.escape_to_safe_ground: share of the farthest reachable distance (shoal)
  safe_ground_settle_iterations: 200  # rules.escape_to_safe_ground: first integration of the arena map (shoal)
  escape_repulsion_weight: 0.5      # rules.escape_keeps_distance: weight of an Escape robot's repulsion (shoal)
  escape_course_half_angle: 30      # rules.escape_towards_leader: safe ground within this angle of where its leaders were [deg] (shoal)
adaptive:
  stride: 0.1      # U per control step (open)
  initial_alpha_A: 0.5     # (paper)
  fixed_alpha_A: 0.5       # fixed-ratio ablation (open)
  average_over: 1  # Avr(i) over the k nearest neighbours (open)
max_speed: 1.4     # V_max [m/s] (paper)
sensing_range: 8   # R_s [m] (paper)
align: hold        # what an Align robot does (open)
threat_memory_merge: 1   # [m] (open)
rules:             # shoal's rules: every one is false in the paper's method (deploy/params/paper.yaml)
  remember_target: true          # a follower that loses sight of all it follows heads for where it last saw one
  search_when_cut_off: true      # a follower that no longer sees a lower index searches where it last saw one
  full_memory_pull: true         # the pull toward a remembered place is C_A, not alpha_A * C_A
  go_on_when_lost: true          # a follower that finds nobody at the remembered place goes on R_s, once
  escape_no_return: true         # the Escape robot never steers back to the neuron it came from while another is a candidate
  repulsion_bodies: true         # robots within robot_obstacle_distance are -E on a follower's repulsion map too
  handoff_needs_no_threat: true  # the Escape robot hands over only while it senses no threat itself
  new_threat_in_range_only: true # a threat is new to a follower only when it appears within range
  skip_obstacle_cells: true      # an obstacle neuron is never a command neuron
  inhibited_fallback: true       # eq. (14) with no candidate takes the least inhibited neighbour
  inhibition_without_bodies: false  # sum [x_l]- of eq. (25) from obstacles and walls alone, not robot bodies
  escape_to_safe_ground: true    # the Escape robot climbs towards safe ground (+E) instead of descending the threats' activity
  escape_distance_grows: false   # d_s grows with the robots the Escape robot has seen
  flee_flight_origin: true       # an Escape robot keeps its escape distance from where it joined the escape
  escape_keeps_distance: true    # an Escape robot keeps R_d from other Escape robots
  newest_escape_leads: true      # an Escape robot hands over to one it sees turned Escape after it did
  flee_alarm_places: true        # an Escape robot keeps its distance from where it saw neighbours turn Escape
  escape_towards_leader: true    # a follower turning Escape heads for safe ground towards the robots it followed
